# tests of rpd::demo (framework/demo)
rpd_add_test(demo_teach_bowl_test SOURCES teach_bowl_test.cc DEPS rpd::demo)
rpd_add_test(demo_operator_test SOURCES operator_test.cc DEPS rpd::demo)
rpd_add_test(demo_demonstrator_test SOURCES demonstrator_test.cc DEPS rpd::demo)
