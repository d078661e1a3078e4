# Verification suites: each compares the two-body driver (or a law driven directly) with a closed form
# (../closed_forms.hpp), a peer code's run (peer-runs/) or published data (reference-data/), at a stated
# tolerance. One executable per suite.
set(SOILDEM_VERIFICATION_SUITES
  hertz_elastic
  normal_damping
  cohesion
  liquid_bridge
  oblique_impact
  rolling
  peer_runs
  registry
  mindlin
  plastic_adhesion
  jkr
  parallel_bond)

foreach(suite ${SOILDEM_VERIFICATION_SUITES})
  add_executable(verify_${suite} test_${suite}.cpp)
  target_link_libraries(verify_${suite} PRIVATE soildem_verification Boost::unit_test_framework)
  target_compile_definitions(verify_${suite} PRIVATE BOOST_TEST_DYN_LINK
    SOILDEM_PEER_RUNS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/peer-runs"
    SOILDEM_REFERENCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference-data")
  add_test(NAME verify_${suite} COMMAND verify_${suite} --log_level=message --color_output=no)
  set_tests_properties(verify_${suite} PROPERTIES LABELS verification TIMEOUT 120)
endforeach()
