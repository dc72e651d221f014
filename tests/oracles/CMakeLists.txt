rpd_add_test(oracles_oracles_test SOURCES oracles_test.cc DEPS rpd::oracles rpd::induction)
rpd_add_test(oracles_console_pipe_test SOURCES console_pipe_test.cc DEPS rpd::oracles rpd::induction)
rpd_add_test(oracles_config_round_trip_test SOURCES config_round_trip_test.cc DEPS rpd::oracles)
