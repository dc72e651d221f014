set(RPD_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
add_custom_target(rpd_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${RPD_GENERATED_DIR}/framework/core/git_revision.h -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${RPD_GENERATED_DIR}/framework/core/git_revision.h
  COMMENT "" VERBATIM)
configure_file(build_info.h.in ${RPD_GENERATED_DIR}/framework/core/build_info.h @ONLY)

rpd_add_library(core
  SOURCES atomic_file.cc distribution.cc error.cc logging.cc progress.cc provenance.cc random.cc
          safe_path.cc yaml_archive.cc
  PUBLIC_DEPS Eigen3::Eigen yaml-cpp fmt::fmt spdlog::spdlog)
add_dependencies(rpd_core rpd_git_revision)
target_include_directories(rpd_core PRIVATE ${RPD_GENERATED_DIR})
