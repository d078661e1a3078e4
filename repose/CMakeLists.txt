# The compiled protocols are spread over this many files (instantiate_part.cpp compiled once per part, in
# parallel); every compatible combination of the law lists lands in exactly one part.
set(SOILDEM_PROTOCOL_PARTS 4)
set(protocol_parts)
math(EXPR last_part "${SOILDEM_PROTOCOL_PARTS} - 1")
foreach(part RANGE ${last_part})
  set(file ${CMAKE_CURRENT_BINARY_DIR}/instantiate_part_${part}.cpp)
  file(CONFIGURE OUTPUT ${file} CONTENT "#define SOILDEM_PROTOCOL_PART ${part}\n#include \"repose/instantiate_part.cpp\"\n")
  list(APPEND protocol_parts ${file})
endforeach()

# What build_info.cpp records in every run file (build_info.hpp): generated here, included by that file alone, so a
# change of flags recompiles one file, not the protocols. The flags are those that can change a result (the build
# type's and the project's, warnings left out), escaped for a C string and substituted once (@ONLY).
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
get_directory_property(project_options DIRECTORY ${CMAKE_SOURCE_DIR} COMPILE_OPTIONS)
set(build_flags_list ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}} ${project_options})
list(FILTER build_flags_list EXCLUDE REGEX "^-W")
string(JOIN " " build_flags ${build_flags_list})
string(STRIP "${build_flags}" build_flags)
set(build_compiler "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
set(build_type "${CMAKE_BUILD_TYPE}")
foreach(value build_flags build_compiler build_type)
  string(REPLACE "\\" "\\\\" ${value} "${${value}}")
  string(REPLACE "\"" "\\\"" ${value} "${${value}}")
endforeach()
if(SOILDEM_NATIVE)
  set(build_native 1)
else()
  set(build_native 0)
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/build_info_values.hpp @ONLY CONTENT [=[
#define SOILDEM_BUILD_COMPILER "@build_compiler@"
#define SOILDEM_BUILD_TYPE "@build_type@"
#define SOILDEM_BUILD_FLAGS "@build_flags@"
#define SOILDEM_BUILD_NATIVE @build_native@
]=])

add_library(soildem_repose
  build_info.cpp
  config.cpp
  measure.cpp
  repose.cpp
  time_step.cpp
  output.cpp
  lammps_mapping.cpp
  lammps_decks.cpp
  liggghts_export.cpp
  peer_table.cpp
  simd/pair_loop.cpp
  ${protocol_parts})
target_compile_definitions(soildem_repose PRIVATE SOILDEM_PROTOCOL_PARTS=${SOILDEM_PROTOCOL_PARTS})
# The vector pair loop (simd/pair_loop.hpp): its kernels compiled for AVX2 and for AVX-512F, each file alone with its
# instruction set (the rest of the binary stays generic x86-64 and chooses at run time). -ffp-contract=off as the
# project's, again here: with FMA available GCC could otherwise contract a * b + c into one FMA, which rounds once.
# (-mfma beside -mavx512f only because Eigen's headers refuse AVX-512 without it; every AVX-512F CPU has FMA. GCC 12's
# own AVX-512 headers warn of an uninitialised _mm512_undefined_pd, a false positive, GCC PR 105593.)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_sources(soildem_repose PRIVATE simd/pair_kernel_avx2.cpp simd/pair_kernel_avx512.cpp)
  set_source_files_properties(simd/pair_kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
  set_source_files_properties(simd/pair_kernel_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mfma;-ffp-contract=off;-Wno-maybe-uninitialized")
  target_compile_definitions(soildem_repose PUBLIC SOILDEM_VECTOR_KERNELS=1)
endif()
set_source_files_properties(build_info.cpp PROPERTIES INCLUDE_DIRECTORIES ${CMAKE_CURRENT_BINARY_DIR})
# For profiling and benchmark builds only: compile the protocol of these models alone (a minute instead of
# eight), e.g. -DSOILDEM_ONLY_MODELS=HSD-mindlin-linear-C,LSD-coulomb-constant-none (laws' names, rolling
# "none" spelled out). Every other model is refused at run time with the reason. The tests need all models.
set(SOILDEM_ONLY_MODELS "" CACHE STRING "profiling builds: compile only these models (normal-tangential-cohesion-rolling,...)")
if(SOILDEM_ONLY_MODELS)
  target_compile_definitions(soildem_repose PRIVATE "SOILDEM_ONLY_MODELS=\"${SOILDEM_ONLY_MODELS}\"")
  message(STATUS "soildem: protocols compiled for ${SOILDEM_ONLY_MODELS} only (a profiling build)")
endif()
target_link_libraries(soildem_repose PUBLIC soildem_contact_laws nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  PRIVATE GSL::gsl HDF5::HDF5)
target_compile_definitions(soildem_repose PUBLIC SOILDEM_HAVE_REPOSE)
