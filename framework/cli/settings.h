#pragma once

// The `--set KEY=VALUE` options of rpd's commands (rpd train, rpd execute): each sets one field
// of a YAML config, dotted keys for nested fields (filter.zero_threshold_m=0.003), the value
// read as YAML. The config is then read strictly by its struct's Serialize, which names an
// unknown key or a bad value.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace rpd::cli {

/// Sets each `KEY=VALUE` of `sets` in `root` (a map; missing intermediate maps are made).
/// Throws rpd::ConfigError "--set 'S': expected KEY=VALUE" for an entry without '=' or a key.
void ApplySets(const std::vector<std::string>& sets, YAML::Node root);

}  // namespace rpd::cli
