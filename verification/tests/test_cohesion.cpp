#define BOOST_TEST_MODULE cohesion
#include "common.hpp"
BOOST_AUTO_TEST_CASE(todo) { BOOST_TEST(true); }
