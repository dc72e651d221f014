rpd_add_test(execution_execution_test SOURCES execution_test.cc DEPS rpd::execution rpd::oracles)
# the plan check and, through it, the induction's properties on every scenario
rpd_add_test(execution_plan_check_test SOURCES plan_check_test.cc DEPS rpd::execution rpd::oracles)
rpd_add_test(execution_test_worlds_test SOURCES test_worlds_test.cc DEPS rpd::execution)
rpd_add_test(execution_simulation_budget_test SOURCES simulation_budget_test.cc DEPS rpd::execution)
rpd_add_test(execution_simulation_stress_test SOURCES simulation_stress_test.cc DEPS rpd::execution rpd::oracles)
# issue 16: place meanings, joint instantiation, per-iteration loop binding, the place question
rpd_add_test(execution_places_test SOURCES places_test.cc DEPS rpd::execution rpd::oracles)

rpd_add_test(execution_grasp_yaw_test SOURCES grasp_yaw_test.cc DEPS rpd::execution rpd::oracles)
# the transfer's arm configuration, chosen for the straight lines after it
rpd_add_test(execution_transfer_ik_test SOURCES transfer_ik_test.cc DEPS rpd::execution)

rpd_add_test(execution_scenario_reach_test SOURCES scenario_reach_test.cc DEPS rpd::execution)
# issue 16: the place meaning next_to (hand-made worlds; the plan induced from
# tests/data/execution/next_to.yaml)
rpd_add_test(execution_next_to_test SOURCES next_to_test.cc DEPS rpd::execution rpd::oracles)
