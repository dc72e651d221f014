rpd_add_library(analysis
  SOURCES bo_sequence.cc features.cc filter.cc metrics.cc segmenter.cc synthetic_traces.cc tdnn.cc
          evaluation.cc
  PUBLIC_DEPS rpd::core rpd::trace Eigen3::Eigen
  PRIVATE_DEPS rpd::suitesparse NLopt::nlopt nlohmann_json::nlohmann_json)
