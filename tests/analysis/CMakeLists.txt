rpd_add_test(analysis_filter_test SOURCES filter_test.cc DEPS rpd::analysis)
rpd_add_test(analysis_tdnn_test SOURCES tdnn_test.cc DEPS rpd::analysis)
rpd_add_test(analysis_bo_sequence_test SOURCES bo_sequence_test.cc DEPS rpd::analysis)
rpd_add_test(analysis_metrics_test SOURCES metrics_test.cc DEPS rpd::analysis)
rpd_add_test(analysis_synthetic_traces_test SOURCES synthetic_traces_test.cc DEPS rpd::analysis)
rpd_add_test(analysis_segmenter_test SOURCES segmenter_test.cc DEPS rpd::analysis nlohmann_json::nlohmann_json)
rpd_add_test(analysis_cli_test SOURCES cli_test.cc DEPS rpd::core)
# runs the rpd executable
add_dependencies(analysis_cli_test rpd)
rpd_add_test(analysis_corrections_test SOURCES corrections_test.cc DEPS rpd::analysis)
rpd_add_test(analysis_config_round_trip_test SOURCES config_round_trip_test.cc DEPS rpd::analysis)
# runs the rpd executable with RPD_TDNN_ISA set
rpd_add_test(analysis_tdnn_cli_test SOURCES tdnn_cli_test.cc DEPS rpd::analysis)
add_dependencies(analysis_tdnn_cli_test rpd)
