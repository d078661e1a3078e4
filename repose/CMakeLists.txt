add_library(soildem_repose
  config.cpp
  measure.cpp
  repose.cpp
  time_step.cpp
  output.cpp
  instantiate_lsd.cpp
  instantiate_hls.cpp
  instantiate_hsd_a.cpp
  instantiate_hsd_b.cpp)
target_link_libraries(soildem_repose PUBLIC soildem_contact_laws nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  PRIVATE GSL::gsl HDF5::HDF5)
target_compile_definitions(soildem_repose PUBLIC SOILDEM_HAVE_REPOSE)
