# soils/: measured data and the matching arithmetic (the study builds on it)
add_library(soildem_soils src/measured.cpp src/sweep.cpp src/report.cpp src/calibrate.cpp src/run_pool.cpp
            src/run_lock.cpp src/run_cache.cpp src/conditions.cpp src/candidates.cpp src/diagnose.cpp src/diagnose_output.cpp src/pair_search.cpp src/diagnose_screen.cpp src/next_measurement.cpp src/naming_rule.cpp src/compare.cpp src/recommend.cpp
            src/claims.cpp src/claims_files.cpp src/morris.cpp src/sensitivity.cpp src/sensitivity_report.cpp)
target_include_directories(soildem_soils PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(soildem_soils PUBLIC soildem_repose Threads::Threads PRIVATE GSL::gsl)
