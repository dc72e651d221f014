cmake_minimum_required(VERSION 3.25)
project(rpd VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Robot Programming by Demonstration research framework")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RPD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RPD_BUILD_BENCHMARKS "Build the Google Benchmark kernels in bench/" ON)
option(RPD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RPD_WERROR "Treat warnings in rpd's own code as errors" ON)
option(RPD_BUILD_PYTHON "Build the Python package rpd (pybind11) when pybind11 and Python are found" ON)
set(RPD_ONLY_FOLDERS "" CACHE STRING
    "Semicolon list: build only these framework/, tests/ and bench/ folders (empty: all)")

# framework libraries, in dependency order (DESIGN.md section 2); a folder joins the build once it
# has a CMakeLists.txt
set(RPD_FRAMEWORK_FOLDERS core trace world language dialog robot demo analysis induction execution experiment
                          interop)

# the rpd executable's commands use every framework folder and oracles/: with a subset that lacks
# one of them it is not built (nor tests/integration, which runs it), and RpdDependencies looks
# only for what the selected folders need
set(RPD_BUILD_CLI ON)
if(RPD_ONLY_FOLDERS)
  foreach(folder IN LISTS RPD_FRAMEWORK_FOLDERS ITEMS oracles)
    if(NOT folder IN_LIST RPD_ONLY_FOLDERS)
      set(RPD_BUILD_CLI OFF)
    endif()
  endforeach()
  if(NOT RPD_BUILD_CLI)
    message(STATUS "rpd: RPD_ONLY_FOLDERS=${RPD_ONLY_FOLDERS}: no rpd executable, no tests/integration")
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(RpdDependencies)
include(RpdTargets)
foreach(folder IN LISTS RPD_FRAMEWORK_FOLDERS)
  if(RPD_ONLY_FOLDERS AND NOT folder IN_LIST RPD_ONLY_FOLDERS)
    continue()
  endif()
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/framework/${folder}/CMakeLists.txt")
    add_subdirectory(framework/${folder})
  endif()
endforeach()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/oracles/CMakeLists.txt" AND
   (NOT RPD_ONLY_FOLDERS OR "oracles" IN_LIST RPD_ONLY_FOLDERS))
  add_subdirectory(oracles)
endif()
if(RPD_BUILD_CLI)
  add_subdirectory(framework/cli)
endif()
# the Python package (python/): on by default when Debian's pybind11-dev and python3-dev are found
if(RPD_BUILD_CLI AND RPD_BUILD_PYTHON)
  include(RpdPython)
  if(RPD_HAVE_PYTHON)
    add_subdirectory(python)
  endif()
endif()

if(RPD_BUILD_TESTS)
  enable_testing()
  if(RPD_BUILD_CLI)
    add_subdirectory(tests)
  else()
    # what tests/CMakeLists.txt does, without tests/integration (it needs the rpd executable)
    find_package(GTest REQUIRED CONFIG)
    include(GoogleTest)
    foreach(folder IN LISTS RPD_ONLY_FOLDERS)
      if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/tests/${folder}/CMakeLists.txt")
        add_subdirectory(tests/${folder})
      endif()
    endforeach()
  endif()
endif()
if(RPD_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(RpdInstall)
