#define BOOST_TEST_MODULE rolling
#include "common.hpp"
BOOST_AUTO_TEST_CASE(todo) { BOOST_TEST(true); }
