rpd_add_test(core_random_test SOURCES random_test.cc DEPS rpd::core)
rpd_add_test(core_yaml_archive_test SOURCES yaml_archive_test.cc DEPS rpd::core)
rpd_add_test(core_support_test SOURCES support_test.cc DEPS rpd::core)
