#define BOOST_TEST_MODULE peer_runs
#include "common.hpp"
BOOST_AUTO_TEST_CASE(todo) { BOOST_TEST(true); }
