# Repose engine tests on a reduced case (cylinder 25 x 30 mm on a 65 mm base, ~120 spheres of 5 mm).
add_executable(test_repose test_repose.cpp)
target_link_libraries(test_repose PRIVATE soildem_repose Boost::unit_test_framework)
target_compile_definitions(test_repose PRIVATE BOOST_TEST_DYN_LINK)
add_test(NAME repose COMMAND test_repose --log_level=message --color_output=no)
set_tests_properties(repose PROPERTIES LABELS repose TIMEOUT 600)
