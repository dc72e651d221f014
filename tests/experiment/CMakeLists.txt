rpd_add_test(experiment_config_test SOURCES experiment_config_test.cc DEPS rpd::experiment)
rpd_add_test(experiment_runner_test SOURCES runner_test.cc DEPS rpd::experiment)
rpd_add_test(experiment_report_test SOURCES report_test.cc DEPS rpd::experiment rpd::demo)
rpd_add_test(experiment_config_round_trip_test SOURCES config_round_trip_test.cc DEPS rpd::experiment)
