# Finds every external library as Debian 12 ships it (see ../shared/notes/dependencies.md).
# scripts/install-deps installs them all.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
find_package(spdlog REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(SQLite3 REQUIRED)
find_package(CLI11 REQUIRED CONFIG)
find_package(Threads REQUIRED)

# The heavy libraries are looked for only when a selected folder needs them, so that a subset
# such as RPD_ONLY_FOLDERS="core;trace;world;language" configures, builds and tests on a machine without
# Simbody, urdfdom, NLopt, SUNDIALS or SuiteSparse (framework/language/README.md). With no subset
# (the default build, and an installed rpdConfig.cmake, which includes this file from another
# project) every one is required, as before. A folder needs the libraries of the folders it links:
#   Simbody, urdfdom: robot and what links it (demo, execution, experiment)
#   NLopt:            robot, analysis and what links them
#   SUNDIALS:         demo (the CVODE wrapper) and experiment
#   SuiteSparse:      demo (SUNDIALS' KLU), analysis, experiment
#   HDF5:             interop (robomimic datasets)
# The rpd executable (framework/cli) needs all of them; the top-level CMakeLists.txt builds it only
# when every folder it uses is selected (RPD_BUILD_CLI).
set(_rpd_need_simbody TRUE)
set(_rpd_need_nlopt TRUE)
set(_rpd_need_sundials TRUE)
set(_rpd_need_suitesparse TRUE)
set(_rpd_need_hdf5 TRUE)
if(PROJECT_NAME STREQUAL "rpd" AND RPD_ONLY_FOLDERS AND NOT RPD_BUILD_CLI)
  function(_rpd_folders_need out)
    set(_need FALSE)
    foreach(_folder IN LISTS ARGN)
      if(_folder IN_LIST RPD_ONLY_FOLDERS)
        set(_need TRUE)
      endif()
    endforeach()
    set(${out} ${_need} PARENT_SCOPE)
  endfunction()
  _rpd_folders_need(_rpd_need_simbody robot demo execution experiment)
  _rpd_folders_need(_rpd_need_nlopt robot demo analysis execution experiment)
  _rpd_folders_need(_rpd_need_sundials demo experiment)
  _rpd_folders_need(_rpd_need_suitesparse demo analysis experiment)
  _rpd_folders_need(_rpd_need_hdf5 interop)
  set(_rpd_skipped)
  if(NOT _rpd_need_simbody)
    list(APPEND _rpd_skipped Simbody urdfdom)
  endif()
  foreach(_dep NLopt SUNDIALS SuiteSparse HDF5)
    string(TOLOWER ${_dep} _lower)
    if(NOT _rpd_need_${_lower})
      list(APPEND _rpd_skipped ${_dep})
    endif()
  endforeach()
  if(_rpd_skipped)
    list(JOIN _rpd_skipped ", " _rpd_skipped)
    message(STATUS "rpd: RPD_ONLY_FOLDERS=${RPD_ONLY_FOLDERS}: not looking for ${_rpd_skipped}")
  endif()
endif()

if(_rpd_need_simbody)
  # Simbody: shared libraries only; targets without namespace. Debian's build has no NDEBUG, so
  # every source that includes Simbody headers must be compiled without it (rpd_simbody_sources).
  find_package(Simbody REQUIRED CONFIG)

  # urdfdom ships no version file: no version argument
  find_package(urdfdom REQUIRED CONFIG)
endif()

if(_rpd_need_nlopt)
  # NLopt: two config files share the name; take the C++ one only
  find_package(NLopt 2.7 REQUIRED CONFIG
               PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt NO_DEFAULT_PATH)
endif()

if(_rpd_need_sundials)
  # SUNDIALS: linked statically (its C symbols clash with the copy inside libSimTKmath.so)
  find_package(SUNDIALS 6.4 REQUIRED CONFIG
               COMPONENTS cvode nvecserial sunmatrixsparse sunlinsolklu sunmatrixdense sunlinsoldense)
endif()

if(_rpd_need_suitesparse)
  # SuiteSparse 5.12 has no CMake config and no pkg-config file: wrap it in an imported target of
  # ours
  find_path(RPD_SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
  set(_rpd_ss_libs)
  foreach(_lib cholmod klu amd colamd camd ccolamd btf suitesparseconfig)
    find_library(RPD_SUITESPARSE_${_lib}_LIBRARY NAMES ${_lib} REQUIRED)
    list(APPEND _rpd_ss_libs "${RPD_SUITESPARSE_${_lib}_LIBRARY}")
  endforeach()
  if(NOT TARGET rpd::suitesparse)
    add_library(rpd::suitesparse INTERFACE IMPORTED)
    set_target_properties(rpd::suitesparse PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${RPD_SUITESPARSE_INCLUDE_DIR}"
      INTERFACE_LINK_LIBRARIES "${_rpd_ss_libs}")
  endif()
  file(STRINGS "${RPD_SUITESPARSE_INCLUDE_DIR}/SuiteSparse_config.h" _ss_version_lines
       REGEX "#define SUITESPARSE_MAIN_VERSION|#define SUITESPARSE_SUB_VERSION|#define SUITESPARSE_SUBSUB_VERSION")
endif()

if(_rpd_need_hdf5)
  # HDF5: the serial C library of libhdf5-dev by its own pkg-config name (Debian also ships an
  # OpenMPI build, which the generic hdf5.pc may point to)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(RPD_HDF5 REQUIRED IMPORTED_TARGET hdf5-serial)
endif()

# SUNDIALS static, with its symbols kept out of any dynamic symbol table
if(_rpd_need_sundials AND NOT TARGET rpd::sundials)
  add_library(rpd::sundials INTERFACE IMPORTED)
  set_target_properties(rpd::sundials PROPERTIES
    INTERFACE_LINK_LIBRARIES "SUNDIALS::cvode_static;SUNDIALS::nvecserial_static;SUNDIALS::sunmatrixsparse_static;SUNDIALS::sunlinsolklu_static;SUNDIALS::sunmatrixdense_static;SUNDIALS::sunlinsoldense_static;SUNDIALS::sunnonlinsolfixedpoint_static;rpd::suitesparse"
    INTERFACE_LINK_OPTIONS "LINKER:--exclude-libs,ALL")
endif()

# optional extras: MPI (distributed runs) and PLplot (figures)
find_package(MPI COMPONENTS C)
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(PLPLOT IMPORTED_TARGET plplot-c++)
endif()

# versions recorded by `rpd version` that have no run-time query
set(RPD_URDFDOM_VERSION "unknown")
if(_rpd_need_simbody)
  execute_process(COMMAND dpkg-query -W "-f=\${Version}" liburdfdom-dev
                  OUTPUT_VARIABLE RPD_URDFDOM_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT RPD_URDFDOM_VERSION)
    set(RPD_URDFDOM_VERSION "${urdfdom_VERSION}")
  endif()
endif()
set(RPD_SIMBODY_CONFIG_VERSION "${Simbody_VERSION}")
