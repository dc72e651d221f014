rpd_add_test(execution_execution_test SOURCES execution_test.cc DEPS rpd::execution rpd::oracles)
