# soils/: measured data and the matching arithmetic (the study builds on it)
add_library(soildem_soils src/measured.cpp)
target_include_directories(soildem_soils PUBLIC ${CMAKE_SOURCE_DIR})
