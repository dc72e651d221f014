# Fails when the link closure of rpd_world or rpd_language (CLOSURE, written at configure time by
# tests/language/CMakeLists.txt) or the NEEDED entries of the test EXECUTABLES (READELF -d) name
# Simbody, SUNDIALS, urdfdom, NLopt, SuiteSparse or an rpd library that links them.
#   cmake -DCLOSURE=FILE -DREADELF=PATH -DEXECUTABLES="A;B" -P without_heavy_dependencies_test.cmake
set(forbidden "SimTK|[Ss]imbody|SUNDIALS|sundials|urdf|console_bridge|tinyxml|NLopt|nlopt|[Ss]uite[Ss]parse|cholmod|klu|rpd_robot|rpd_demo|rpd::robot|rpd::demo")

file(STRINGS "${CLOSURE}" lines)
list(LENGTH lines n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "${CLOSURE}: expected two lines (rpd_world, rpd_language), got ${n}")
endif()
foreach(line IN LISTS lines)
  # sanity: the closure was computed (both reach rpd_core and Eigen)
  if(NOT line MATCHES "rpd_core" OR NOT line MATCHES "Eigen3::Eigen")
    message(FATAL_ERROR "${CLOSURE}: a closure without rpd_core and Eigen3::Eigen: ${line}")
  endif()
  if(line MATCHES "(${forbidden})")
    message(FATAL_ERROR "link closure names ${CMAKE_MATCH_1}: ${line}")
  endif()
  message(STATUS "${line}")
endforeach()

foreach(exe IN LISTS EXECUTABLES)
  execute_process(COMMAND "${READELF}" -d "${exe}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "\\(NEEDED\\)")
    message(FATAL_ERROR "${READELF} -d ${exe} failed (${rc}): ${err}")
  endif()
  string(REGEX MATCHALL "Shared library: \\[[^]]*\\]" needed "${out}")
  foreach(lib IN LISTS needed)
    if(lib MATCHES "(${forbidden})")
      message(FATAL_ERROR "${exe} needs ${lib}")
    endif()
  endforeach()
  message(STATUS "${exe}: ${needed}")
endforeach()
