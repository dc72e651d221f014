rpd_add_test(world_relations_test SOURCES relations_test.cc DEPS rpd::world)
