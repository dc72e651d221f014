#include "framework/cli/settings.h"

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::cli {

void ApplySets(const std::vector<std::string>& sets, YAML::Node root) {
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ConfigError(fmt::format("--set '{}': expected KEY=VALUE", s));
    }
    const std::string key = s.substr(0, eq);
    YAML::Node node = root;
    size_t from = 0;
    for (size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', from)) {
      const std::string part = key.substr(from, dot - from);
      if (!node[part]) node[part] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[part]);
      from = dot + 1;
    }
    node[key.substr(from)] = YAML::Load(s.substr(eq + 1));
  }
}

}  // namespace rpd::cli
