rpd_add_test(language_condition_test SOURCES condition_test.cc DEPS rpd::language)
rpd_add_test(language_symbolic_state_test SOURCES symbolic_state_test.cc DEPS rpd::language)
rpd_add_test(language_text_format_test SOURCES text_format_test.cc DEPS rpd::language)
rpd_add_test(language_translator_test SOURCES translator_test.cc DEPS rpd::language)
