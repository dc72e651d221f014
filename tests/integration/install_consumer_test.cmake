# Installs the build tree into a scratch prefix, builds tests/integration/consumer against it and
# runs it. Called by CTest with -DBINARY_DIR=... -DSOURCE_DIR=... -DWORK_DIR=...
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BINARY_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
foreach(path bin/rpd lib/cmake/rpd/rpdConfig.cmake include/rpd/framework/core/random.h)
  if(NOT EXISTS "${WORK_DIR}/prefix/${path}")
    message(FATAL_ERROR "not installed: ${path}")
  endif()
endforeach()
# a sanitized rpd needs a sanitized consumer (the runtime comes with the link flags)
set(extra "")
if(SANITIZE)
  set(extra "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined"
            "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/integration/consumer"
                        -B "${WORK_DIR}/build" -G Ninja "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix"
                        -DCMAKE_BUILD_TYPE=Release ${extra}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/build"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed:\n${out}\n${err}")
endif()
# the consumer loads the PUMA 260, runs forward kinematics and Simbody, CVODE and the demo library
set(urdf "${SOURCE_DIR}/robots/puma260/puma260.urdf")
execute_process(COMMAND "${WORK_DIR}/build/consumer" "${urdf}" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "first 2ccca367a2844b38")
  message(FATAL_ERROR "the consumer ran wrong (${rc}): ${out}${err}")
endif()
foreach(expected "robot puma260 joints 6" "ok 1" "cvode [0-9]+\\.[0-9]+" "sidecar versions [1-9]")
  if(NOT out MATCHES "${expected}")
    message(FATAL_ERROR "the consumer's output lacks '${expected}':\n${out}")
  endif()
endforeach()
# its forward kinematics agrees with the installed rpd's `rpd robot info`
execute_process(COMMAND "${WORK_DIR}/prefix/bin/rpd" robot info "${urdf}" RESULT_VARIABLE rc
                OUTPUT_VARIABLE info)
if(NOT rc EQUAL 0 OR NOT info MATCHES "tool pose at q = 0: position (\\([^)]*\\))")
  message(FATAL_ERROR "the installed rpd robot info failed (${rc}): ${info}")
endif()
set(position "${CMAKE_MATCH_1}")
string(FIND "${out}" "tool at zero ${position}" found)
if(found EQUAL -1)
  message(FATAL_ERROR "the consumer's tool pose differs from rpd robot info ${position}:\n${out}")
endif()
# the installed Python package imports from its prefix alone (no RPD_DATA_DIR, outside the source
# tree) and runs a stage; a sanitized extension needs the sanitizer runtime preloaded: not here
file(GLOB python_inits "${WORK_DIR}/prefix/lib/python3*/dist-packages/rpd/__init__.py")
if(python_inits AND NOT SANITIZE)
  list(GET python_inits 0 python_init)
  get_filename_component(python_package "${python_init}" DIRECTORY)
  get_filename_component(python_path "${python_package}" DIRECTORY)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env --unset=RPD_DATA_DIR "PYTHONPATH=${python_path}" /usr/bin/python3
            -c "import rpd, rpd.results; d = rpd.demonstrate('paper_case', 3, profile='expert'); \
print(rpd.__file__, d.ok, len(d.trace) > 100)"
    WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE py ERROR_VARIABLE pyerr)
  if(NOT rc EQUAL 0 OR NOT py MATCHES "^${python_package}/__init__.py True True")
    message(FATAL_ERROR "the installed Python package failed (${rc}): ${py}${pyerr}")
  endif()
  message(STATUS "python: ${py}")
elseif(NOT SANITIZE AND EXISTS "${BINARY_DIR}/python/rpd/__init__.py")
  message(FATAL_ERROR "the Python package is built but was not installed")
endif()
message(STATUS "consumer: ${out}")
