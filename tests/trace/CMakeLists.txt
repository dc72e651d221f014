rpd_add_test(trace_bo_kind_test SOURCES bo_kind_test.cc DEPS rpd::trace)
rpd_add_test(trace_io_test SOURCES trace_io_test.cc DEPS rpd::trace)
rpd_add_test(trace_bo_sequence_test SOURCES bo_sequence_test.cc DEPS rpd::trace)
rpd_add_test(trace_bo_sequence_io_test SOURCES bo_sequence_io_test.cc DEPS rpd::trace)
