rpd_add_test(dialog_session_test SOURCES session_test.cc DEPS rpd::dialog)
rpd_add_test(dialog_config_round_trip_test SOURCES config_round_trip_test.cc DEPS rpd::dialog)
rpd_add_test(dialog_review_test SOURCES review_test.cc DEPS rpd::dialog)
