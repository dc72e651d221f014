rpd_add_library(language
  SOURCES
    term.cc
    condition.cc
    condition_reference.cc
    literal_index.cc
    symbolic_state.cc
    operator.cc
    text_format.cc
    json_format.cc
    translator.cc
    valii.cc
    plan_check.cc
    world_state.cc
  PUBLIC_DEPS rpd::core rpd::trace rpd::world Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
