# The Python package `rpd` (README.md, "Python"): the extension module rpd._core (pybind11, two
# translation units) plus the pure-Python modules of python/rpd/. Built into
# ${PROJECT_BINARY_DIR}/python/rpd (importable with PYTHONPATH=${PROJECT_BINARY_DIR}/python, as the
# tests do) and installed to RPD_PYTHON_INSTALL_DIR/rpd.

set(_rpd_py_dir ${PROJECT_BINARY_DIR}/python/rpd)

pybind11_add_module(rpd_python_core MODULE NO_EXTRAS src/module.cc src/pipeline.cc)
set_target_properties(rpd_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${_rpd_py_dir})
target_compile_options(rpd_python_core PRIVATE ${RPD_WARNING_FLAGS})
target_include_directories(rpd_python_core PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rpd_python_core PRIVATE
  rpd::experiment rpd::execution rpd::induction rpd::analysis rpd::demo rpd::robot rpd::dialog
  rpd::oracles rpd::language rpd::world rpd::trace rpd::core)

# the pure-Python files, copied beside the module at build time
set(_rpd_py_files __init__.py results.py _core.pyi py.typed)
set(_rpd_py_outputs "")
foreach(f IN LISTS _rpd_py_files)
  add_custom_command(OUTPUT ${_rpd_py_dir}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/rpd/${f} ${_rpd_py_dir}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rpd/${f})
  list(APPEND _rpd_py_outputs ${_rpd_py_dir}/${f})
endforeach()
add_custom_target(rpd_python_files ALL DEPENDS ${_rpd_py_outputs})
add_dependencies(rpd_python_core rpd_python_files)
# `cmake --build --target rpd_python` builds the whole package
add_custom_target(rpd_python DEPENDS rpd_python_core rpd_python_files)

# the installed module finds the shared librpd_demo_ode.so in PREFIX/lib, wherever PREFIX is
file(RELATIVE_PATH _rpd_py_to_lib /prefix/${RPD_PYTHON_INSTALL_DIR}/rpd /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(rpd_python_core PROPERTIES INSTALL_RPATH "$ORIGIN/${_rpd_py_to_lib}")
install(TARGETS rpd_python_core LIBRARY DESTINATION ${RPD_PYTHON_INSTALL_DIR}/rpd)
list(TRANSFORM _rpd_py_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/rpd/)
install(FILES ${_rpd_py_files} DESTINATION ${RPD_PYTHON_INSTALL_DIR}/rpd)
