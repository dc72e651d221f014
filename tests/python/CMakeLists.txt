# The Python package's tests (pytest, Debian's python3-pytest), one CTest test per file, run with
# the package from the build tree.
if(NOT TARGET rpd_python_core)
  return()
endif()
file(GLOB _rpd_py_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file IN LISTS _rpd_py_tests)
  get_filename_component(_name ${test_file} NAME_WE)
  add_test(NAME python.${_name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${_name} PROPERTIES TIMEOUT 300 LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;RPD_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()
# the example script runs as the README says
add_test(NAME python.example_python_oracle
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python_oracle.py
                 ${CMAKE_CURRENT_BINARY_DIR}/example_kb
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python.example_python_oracle PROPERTIES TIMEOUT 120 LABELS python
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1"
  PASS_REGULAR_EXPRESSION "OG1 ; if not space\\(cylinder,\\(-70 180 530\\)\\) then OG2 ; OG4")
