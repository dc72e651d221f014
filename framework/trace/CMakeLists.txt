rpd_add_library(trace
  SOURCES bo_kind.cc bo_sequence.cc bo_sequence_io.cc reviewed.cc trace.cc trace_io.cc
  PUBLIC_DEPS rpd::core Eigen3::Eigen nlohmann_json::nlohmann_json)
