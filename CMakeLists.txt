cmake_minimum_required(VERSION 3.20)
project(soildem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic)
# sqrt as one instruction (no errno branch around it): soildem never reads errno, and a negative argument is a
# NaN either way, which the engine's checks catch. IEEE results are unchanged; no -ffast-math.
# No contraction of a * b + c into one FMA (GCC's default for C++ is -ffp-contract=fast): a generic x86-64 build has
# no FMA to contract into, but a -march=native build and the AVX-512 pair kernels would, and round differently.
add_compile_options(-fno-math-errno -ffp-contract=off)
# GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC PR 105329)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
option(SOILDEM_NATIVE "Tune for this CPU (-march=native)" OFF)
if(SOILDEM_NATIVE)
  add_compile_options(-march=native)
endif()

# AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize.sh, with CMAKE_BUILD_TYPE=Sanitize): at -O1, where
# the sanitized dispatch over all 141 models (verification/two_body.cpp) compiles in minutes (at -O2 -g, not in 10).
# Any finding aborts the test that made it.
option(SOILDEM_SANITIZE "Build with -fsanitize=address,undefined (scripts/sanitize.sh)" OFF)
if(SOILDEM_SANITIZE)
  add_compile_options(-O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined,float-cast-overflow
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(Threads REQUIRED)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Boost REQUIRED COMPONENTS unit_test_framework)

# contact_laws/: the laws, their combinations and the rules (Eigen only)
add_library(soildem_contact_laws
  contact_laws/normal/damping.cpp
  contact_laws/parameters.cpp
  contact_laws/registry.cpp)
target_include_directories(soildem_contact_laws PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(soildem_contact_laws PUBLIC Eigen3::Eigen)

# verification/: the two-body driver
add_library(soildem_verification verification/two_body.cpp)
target_link_libraries(soildem_verification PUBLIC soildem_contact_laws)

# repose/: the DEM engine and the lifted-cylinder test
if(EXISTS ${CMAKE_SOURCE_DIR}/repose/CMakeLists.txt)
  add_subdirectory(repose)
endif()

# soils/: measured data, matching
add_subdirectory(soils)

# the command line: every cli/*.cpp is one command (or the entry point)
file(GLOB SOILDEM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cli/*.cpp)
if(SOILDEM_CLI_SOURCES)
  add_executable(soildem ${SOILDEM_CLI_SOURCES})
  target_link_libraries(soildem PRIVATE soildem_verification nlohmann_json::nlohmann_json CLI11::CLI11)
  if(TARGET soildem_repose)
    target_link_libraries(soildem PRIVATE soildem_repose soildem_soils)
    target_compile_definitions(soildem PRIVATE SOILDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
endif()

enable_testing()
# One Boost.Test suite as a ctest test: soildem_boost_test(TARGET t NAME n SOURCE f.cpp LABEL l TIMEOUT s
# [LIBS ...] [DEFINES ...] [BINARY]). BINARY: the suite drives the soildem binary, whose path it gets after `--`.
function(soildem_boost_test)
  cmake_parse_arguments(T "BINARY" "TARGET;NAME;SOURCE;LABEL;TIMEOUT" "LIBS;DEFINES" ${ARGN})
  add_executable(${T_TARGET} ${T_SOURCE})
  target_include_directories(${T_TARGET} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(${T_TARGET} PRIVATE ${T_LIBS} Boost::unit_test_framework)
  target_compile_definitions(${T_TARGET} PRIVATE BOOST_TEST_DYN_LINK ${T_DEFINES})
  set(args --log_level=message --color_output=no)
  if(T_BINARY)
    add_dependencies(${T_TARGET} soildem)
    list(APPEND args -- $<TARGET_FILE:soildem>)
  endif()
  add_test(NAME ${T_NAME} COMMAND ${T_TARGET} ${args})
  set_tests_properties(${T_NAME} PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT})
endfunction()
foreach(dir verification/tests repose/tests soils/tests scripts/bench)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
