# tests of the rpd executable's own types (framework/cli); its commands are tested by running it
# (tests/integration and each folder's cli_test)
rpd_add_test(cli_world_labels_test SOURCES world_labels_test.cc DEPS rpd::core)
