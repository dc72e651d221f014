# Helpers that give every rpd target the same flags.

set(RPD_WARNING_FLAGS -Wall -Wextra -Wpedantic)

# The test executables' own code is compiled at -O0 whatever the build type: most of a test
# file's compile time is the optimizer working on GoogleTest's expanded macros, and the framework
# code the tests call keeps the build type's flags. Measured side by side on the whole suite
# (2 cores, no ccache): the 88 test files build with less CPU time at -O0 than at -O1 (one file:
# 9.2 s against 15.6 s), and `ctest` takes the same time (81.6 s against 85.5 s at -O1; the
# slowest test bodies are the framework's code). RPD_TEST_OPTIMIZATION sets another level.
set(RPD_TEST_OPTIMIZATION "" CACHE STRING
    "Optimization flag for the test executables' own sources (empty: -O0)")
if(RPD_TEST_OPTIMIZATION STREQUAL "")
  set(RPD_TEST_OPTIMIZATION -O0)
endif()
if(RPD_WERROR)
  list(APPEND RPD_WARNING_FLAGS -Werror)
endif()

set(RPD_SANITIZE_SUFFIX "")
if(RPD_SANITIZE)
  set(RPD_SANITIZE_SUFFIX "+asan+ubsan")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# rpd_add_library(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
#   One library per framework folder: target rpd_NAME, alias rpd::NAME. Headers are included by
#   their path from the repository root: #include "framework/NAME/header.h".
function(rpd_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(rpd_${name} STATIC ${ARG_SOURCES})
  add_library(rpd::${name} ALIAS rpd_${name})
  set_target_properties(rpd_${name} PROPERTIES OUTPUT_NAME rpd_${name} EXPORT_NAME ${name})
  target_include_directories(rpd_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/rpd>)
  target_compile_options(rpd_${name} PRIVATE ${RPD_WARNING_FLAGS})
  target_link_libraries(rpd_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_property(GLOBAL APPEND PROPERTY RPD_LIBRARY_TARGETS rpd_${name})
endfunction()

# rpd_simbody_sources(FILE ...)
#   Debian's Simbody was compiled without NDEBUG and SimTK::CacheEntryInfo changes layout with it:
#   sources that include Simbody headers must not see NDEBUG, whatever the build type. Simbody 3.7's
#   headers also do not compile as C++20 (its index types' operator== become ambiguous with C++20's
#   reversed candidates), so these sources are C++17; the core headers they include stay C++17-clean.
function(rpd_simbody_sources)
  set_source_files_properties(${ARGN} DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                              PROPERTIES COMPILE_OPTIONS "-UNDEBUG;-std=c++17")
endfunction()

# rpd_add_test(NAME SOURCES ... DEPS ... [LABELS ...] [TIMEOUT s])
#   One GoogleTest executable registered with CTest test by test (gtest_discover_tests).
function(rpd_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${RPD_WARNING_FLAGS} ${RPD_TEST_OPTIMIZATION})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    RPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RPD_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set(_props TIMEOUT ${ARG_TIMEOUT})
  if(ARG_LABELS)
    list(APPEND _props LABELS "${ARG_LABELS}")
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES ${_props}
    DISCOVERY_TIMEOUT 60)
endfunction()

# rpd_add_subfolders()
#   add_subdirectory for every folder beside the calling CMakeLists.txt that has a CMakeLists.txt
#   (tests/ and bench/ mirror framework/; RPD_ONLY_FOLDERS restricts them like framework/).
function(rpd_add_subfolders)
  file(GLOB _dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT _dirs)
  foreach(dir IN LISTS _dirs)
    get_filename_component(_name ${dir} NAME)
    if(RPD_ONLY_FOLDERS AND NOT _name IN_LIST RPD_ONLY_FOLDERS AND NOT _name STREQUAL "integration")
      continue()
    endif()
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endfunction()
