rpd_add_test(execution_execution_test SOURCES execution_test.cc DEPS rpd::execution rpd::oracles)
rpd_add_test(execution_simulation_budget_test SOURCES simulation_budget_test.cc DEPS rpd::execution)
rpd_add_test(execution_simulation_stress_test SOURCES simulation_stress_test.cc DEPS rpd::execution rpd::oracles)
