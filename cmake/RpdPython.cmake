# Finds what the Python package needs: Debian's /usr/bin/python3 (or Python_EXECUTABLE) with its
# development headers, and pybind11 (Debian's pybind11-dev). Sets RPD_HAVE_PYTHON and
# RPD_PYTHON_INSTALL_DIR (where `cmake --install` puts the package, relative to the prefix:
# lib/python3.X/dist-packages by default, on the path of Debian's python3 for the prefix /usr/local).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the rpd package is built for")
endif()
find_package(Python 3.8 QUIET COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
set(RPD_HAVE_PYTHON OFF)
if(Python_FOUND AND pybind11_FOUND)
  set(RPD_HAVE_PYTHON ON)
  set(RPD_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
      CACHE STRING "Where cmake --install puts the Python package rpd (relative to the prefix)")
  message(STATUS "rpd: Python package for ${Python_EXECUTABLE} (${Python_VERSION}), pybind11 ${pybind11_VERSION}")
else()
  message(STATUS "rpd: no Python package (needs python3-dev and pybind11-dev; RPD_BUILD_PYTHON=OFF silences this)")
endif()
