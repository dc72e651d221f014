rpd_add_test(dialog_session_test SOURCES session_test.cc DEPS rpd::dialog)
