# rpd generate -> rpd export --format robomimic -> h5py -> rpd import: the keys and shapes
# robomimic's loader reads are there, and the imported traces are byte-identical to the generated
# ones. Bad inputs exit 2 with the file named.
file(REMOVE_RECURSE "${WORK_DIR}")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN} exited ${rc}:\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run("${RPD}" generate --scenario paper_case --count 2 --seed 5 --profile expert
    --out "${WORK_DIR}/demos")
run("${RPD}" export --format robomimic "${WORK_DIR}/demos" -o "${WORK_DIR}/demos.hdf5")
if(NOT out MATCHES "wrote 2 demonstrations")
  message(FATAL_ERROR "rpd export: ${out}")
endif()
execute_process(COMMAND "${PYTHON}" -c "import h5py" RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PYTHON} has no h5py (python3-h5py): run scripts/install-deps")
endif()
run("${PYTHON}" "${SOURCE_DIR}/tests/interop/robomimic_h5py_check.py" "${WORK_DIR}/demos.hdf5" 2)
message(STATUS "${out}")
run("${RPD}" import "${WORK_DIR}/demos.hdf5" -o "${WORK_DIR}/back")
file(GLOB generated RELATIVE "${WORK_DIR}/demos" "${WORK_DIR}/demos/*.csv" "${WORK_DIR}/demos/*_*.json")
list(LENGTH generated count)
if(NOT count EQUAL 4)
  message(FATAL_ERROR "expected 2 traces with sidecars; got ${generated}")
endif()
foreach(f IN LISTS generated)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK_DIR}/demos/${f}"
                          "${WORK_DIR}/back/${f}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "rpd import: ${f} differs from the generated one")
  endif()
endforeach()

# bad inputs: exit 2, the file named
execute_process(COMMAND "${RPD}" import "${WORK_DIR}/demos/paper_case_0000.csv" -o "${WORK_DIR}/x"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "paper_case_0000.csv: not an HDF5 file")
  message(FATAL_ERROR "rpd import of a CSV: exit ${rc}:\n${err}")
endif()
file(MAKE_DIRECTORY "${WORK_DIR}/minimal")
file(WRITE "${WORK_DIR}/minimal/m.csv"
     "t,bowl_x,bowl_y,bowl_z,bowl_rx,bowl_ry,bowl_rz,tcp_x,tcp_y,tcp_z,grip_counts\n"
     "0,0,0,0,0,0,0,0.2,0.2,0.5,4939\n")
execute_process(COMMAND "${RPD}" export --format robomimic "${WORK_DIR}/minimal"
                        -o "${WORK_DIR}/m.hdf5" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "m.csv: expected a full trace with state columns"
   OR EXISTS "${WORK_DIR}/m.hdf5")
  message(FATAL_ERROR "rpd export of a minimal trace: exit ${rc}:\n${err}")
endif()
