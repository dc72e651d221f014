rpd_add_test(induction_paper_case_test SOURCES paper_case_test.cc DEPS rpd::induction rpd::oracles)
rpd_add_test(induction_properties_test SOURCES properties_test.cc DEPS rpd::induction rpd::oracles)
rpd_add_test(induction_knowledge_base_test SOURCES knowledge_base_test.cc DEPS rpd::induction rpd::oracles)
