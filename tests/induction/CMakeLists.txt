rpd_add_test(induction_paper_case_test SOURCES paper_case_test.cc DEPS rpd::induction rpd::oracles)
