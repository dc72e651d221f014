rpd_add_test(world_shape_test SOURCES shape_test.cc DEPS rpd::world)
rpd_add_test(world_relations_test SOURCES relations_test.cc DEPS rpd::world)
rpd_add_test(world_world_file_test SOURCES world_file_test.cc DEPS rpd::world)
rpd_add_test(world_scenario_test SOURCES scenario_test.cc DEPS rpd::world)
