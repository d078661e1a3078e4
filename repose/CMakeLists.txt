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

add_library(soildem_repose
  config.cpp
  measure.cpp
  repose.cpp
  time_step.cpp
  output.cpp
  lammps_mapping.cpp
  lammps_decks.cpp
  liggghts_export.cpp
  peer_table.cpp
  ${protocol_parts})
target_compile_definitions(soildem_repose PRIVATE SOILDEM_PROTOCOL_PARTS=${SOILDEM_PROTOCOL_PARTS})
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
