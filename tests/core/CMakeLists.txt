rpd_add_test(core_random_test SOURCES random_test.cc DEPS rpd::core)
rpd_add_test(core_yaml_archive_test SOURCES yaml_archive_test.cc DEPS rpd::core)
rpd_add_test(core_support_test SOURCES support_test.cc DEPS rpd::core)
# RPD_ASSERT compiled with and without NDEBUG (one translation unit each)
rpd_add_test(core_assert_tier_test
             SOURCES assert_tier_test.cc assert_tier_debug.cc assert_tier_ndebug.cc DEPS rpd::core)

# cmake/GitRevision.cmake (the git line of `rpd version`) on a scratch repository: -dirty
add_test(NAME core_git_revision_dirty
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/git_revision
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision_test.cmake)
rpd_add_test(core_safe_path_test SOURCES safe_path_test.cc DEPS rpd::core)
