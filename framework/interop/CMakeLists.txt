# rpd::interop: demonstrations in other tools' formats (robomimic's HDF5 layout), through the
# serial HDF5 C library (libhdf5-dev; found in cmake/RpdDependencies.cmake).
rpd_add_library(interop
  SOURCES hdf5_file.cc robomimic.cc
  PUBLIC_DEPS rpd::core rpd::trace PkgConfig::RPD_HDF5
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
