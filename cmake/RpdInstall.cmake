# cmake --install: libraries, public headers, rpd, and rpdConfig.cmake so that another project can
# find_package(rpd) and link rpd::framework.
include(CMakePackageConfigHelpers)

get_property(_rpd_libs GLOBAL PROPERTY RPD_LIBRARY_TARGETS)
add_library(rpd_framework INTERFACE)
add_library(rpd::framework ALIAS rpd_framework)
set_target_properties(rpd_framework PROPERTIES EXPORT_NAME framework)
target_link_libraries(rpd_framework INTERFACE ${_rpd_libs})

install(TARGETS ${_rpd_libs} rpd_framework EXPORT rpdTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rpd)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/framework/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rpd/framework
        FILES_MATCHING PATTERN "*.h" PATTERN "cli" EXCLUDE)
install(DIRECTORY ${PROJECT_BINARY_DIR}/generated/framework/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rpd/framework FILES_MATCHING PATTERN "*.h")
install(EXPORT rpdTargets NAMESPACE rpd:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rpd)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rpdConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rpdConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rpd)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rpdConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rpdConfig.cmake ${PROJECT_BINARY_DIR}/rpdConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/RpdDependencies.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rpd)
