# The rpd executable: main.cc plus every commands_*.cc (each registers its own subcommands).
file(GLOB RPD_CLI_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands_*.cc)
add_executable(rpd main.cc library_versions.cc settings.cc ${RPD_CLI_COMMAND_SOURCES})
target_compile_options(rpd PRIVATE ${RPD_WARNING_FLAGS})
get_property(_rpd_libs GLOBAL PROPERTY RPD_LIBRARY_TARGETS)
target_link_libraries(rpd PRIVATE ${_rpd_libs} CLI11::CLI11 NLopt::nlopt SQLite::SQLite3
                      nlohmann_json::nlohmann_json rpd::suitesparse)
target_include_directories(rpd PRIVATE
  $<TARGET_PROPERTY:SUNDIALS::cvode_static,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(rpd PRIVATE RPD_URDFDOM_VERSION="${RPD_URDFDOM_VERSION}"
                                       RPD_SIMBODY_CONFIG_VERSION="${RPD_SIMBODY_CONFIG_VERSION}")
if(TARGET rpd_robot)
  target_compile_definitions(rpd PRIVATE RPD_HAVE_ROBOT=1)
endif()
# the installed rpd finds the shared librpd_demo_ode.so beside it (PREFIX/lib), wherever PREFIX is
set_target_properties(rpd PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS rpd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
