# rpd::demo_ode: CVODE behind an interface without SUNDIALS types, as a shared library that links
# SUNDIALS statically with its symbols hidden (see ode_solver.h for why).
add_library(rpd_demo_ode SHARED ode_solver.cc)
add_library(rpd::demo_ode ALIAS rpd_demo_ode)
set_target_properties(rpd_demo_ode PROPERTIES OUTPUT_NAME rpd_demo_ode EXPORT_NAME demo_ode
                      CXX_VISIBILITY_PRESET default)
target_include_directories(rpd_demo_ode PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/rpd>)
target_compile_options(rpd_demo_ode PRIVATE ${RPD_WARNING_FLAGS})
target_link_libraries(rpd_demo_ode PUBLIC rpd::core Eigen3::Eigen PRIVATE rpd::sundials)
target_link_options(rpd_demo_ode PRIVATE "LINKER:--no-undefined")
set_property(GLOBAL APPEND PROPERTY RPD_LIBRARY_TARGETS rpd_demo_ode)

# rpd::demo: the demonstrator (operator model, teach bowl, co-simulation with the Simbody PUMA).
rpd_add_library(demo
  SOURCES demonstrator.cc generate.cc operator_model.cc operator_profile.cc teach_bowl.cc
          trace_plot.cc
  PUBLIC_DEPS rpd::core rpd::world rpd::trace rpd::robot rpd::demo_ode)
# scenario names and the robot description resolve against the source tree (generate.h)
set_source_files_properties(generate.cc PROPERTIES
  COMPILE_DEFINITIONS RPD_DEMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# trace plots (trace_plot.h) with PLplot when it is available
if(TARGET PkgConfig::PLPLOT)
  target_link_libraries(rpd_demo PRIVATE PkgConfig::PLPLOT)
  target_compile_definitions(rpd_demo PRIVATE RPD_HAVE_PLPLOT=1)
endif()
