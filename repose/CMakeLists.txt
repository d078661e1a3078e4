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
  ${protocol_parts})
target_compile_definitions(soildem_repose PRIVATE SOILDEM_PROTOCOL_PARTS=${SOILDEM_PROTOCOL_PARTS})
target_link_libraries(soildem_repose PUBLIC soildem_contact_laws nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  PRIVATE GSL::gsl HDF5::HDF5)
target_compile_definitions(soildem_repose PUBLIC SOILDEM_HAVE_REPOSE)
