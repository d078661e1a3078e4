# Micro-benchmark of one contact-force evaluation per combination (Google Benchmark). Not a test:
#   cmake --build build --target contact_force_bench && build/scripts/bench/contact_force_bench
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(contact_force_bench contact_force_bench.cpp)
  target_link_libraries(contact_force_bench PRIVATE soildem_contact_laws benchmark::benchmark)
else()
  message(STATUS "Google Benchmark not found (apt-get install libbenchmark-dev): contact_force_bench skipped")
endif()
