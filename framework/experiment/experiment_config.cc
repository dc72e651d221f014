#include "framework/experiment/experiment_config.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <system_error>

#include <fmt/format.h>

#include "framework/core/atomic_file.h"
#include "framework/demo/generate.h"
#include "framework/world/scenario.h"

namespace rpd::experiment {

namespace {

std::string YamlText(const YAML::Node& node) {
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

// sets node[path] (dotted) = value, creating maps on the way
void SetPath(YAML::Node root, const std::string& path, const YAML::Node& value) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  // yaml-cpp's Node::operator= assigns through the reference: rebind with reset()
  YAML::Node node;
  node.reset(root);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!node[parts[i]] || node[parts[i]].IsNull())
      node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node child = node[parts[i]];
    node.reset(child);
  }
  node[parts.back()] = value;
}

// The mark of the value at a dotted path in a config node (the node itself when the path is
// absent: a default was used).
YAML::Mark MarkOf(const YAML::Node& root, const std::string& path) {
  const YAML::Node* node = &root;
  YAML::Node child;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot - start);
    if (!node->IsMap()) return root.Mark();
    const YAML::Node next = static_cast<const YAML::Node&>(*node)[key];
    if (!next) return root.Mark();
    child.reset(next);
    node = &child;
    if (dot == std::string::npos) return child.Mark();
    start = dot + 1;
  }
}

// The files a cell reads (scenario, robot, oracle answers) exist and the scenario reads; checked
// before anything is written, so a bad path is a config error (exit 2) at the value that named it
// rather than a crash of every trial. `checked` holds the (path, value) pairs already found
// good, so that cells sharing a file read it once.
void CheckInputFiles(const ExperimentConfig& config, const YAML::Node& original_root,
                     const std::vector<std::pair<std::string, YAML::Mark>>& swept,
                     const std::string& file_name, std::set<std::string>* checked) {
  auto mark = [&](const std::string& path) {
    for (const auto& [p, m] : swept) {
      if (p == path) return m;
    }
    return MarkOf(original_root, path);
  };
  if (checked->insert("scenario=" + config.scenario).second) {
    std::string scenario_path;
    try {
      scenario_path = demo::ResolveScenarioPath(config.scenario);
    } catch (const ConfigError& e) {
      std::string message = e.what();
      const std::string prefix = "scenario: ";
      if (message.rfind(prefix, 0) == 0) message = message.substr(prefix.size());
      core::ThrowConfigErrorAt(file_name, mark("scenario"), "scenario", message);
    }
    world::LoadScenario(scenario_path);  // a malformed scenario: its own file:line:col message
  }
  namespace fs = std::filesystem;
  const auto check = [&](const std::string& path, const std::string& value, const char* what) {
    if (value.empty() || !checked->insert(path + "=" + value).second) return;
    const std::string resolved = demo::ResolveDataPath(value);
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec)) {
      core::ThrowConfigErrorAt(file_name, mark(path), path,
                               fmt::format("expected {} file; got '{}' (not found; relative paths "
                                           "are tried in the working folder, then in {})",
                                           what, value, demo::DataRoot()));
    }
  };
  check("robot", config.robot, "a robot URDF");
  check("oracle.answers", config.oracle.answers, "an answers");
}

}  // namespace

std::vector<std::string> SweepablePaths() {
  std::vector<std::string> paths;
  const ExperimentConfig defaults;
  for (const auto& field : core::DescribeConfig(defaults)) {
    if (field.type != "map") paths.push_back(field.path);
  }
  return paths;
}

Experiment ParseExperiment(const std::string& text, const std::string& file_name) {
  Experiment experiment;
  experiment.path = file_name;
  experiment.text = text;
  YAML::Node root = core::ParseYaml(text, file_name);
  if (!root.IsMap()) {
    // a document yaml-cpp reads as empty though it has bytes (a byte-order mark and a stray
    // byte: a fuzz finding) has no mark: its start names it
    const YAML::Mark mark = root.Mark().is_null() ? YAML::Mark() : root.Mark();
    core::ThrowConfigErrorAt(
        file_name, mark, "",
        fmt::format("expected a map of settings; got {}", core::DescribeYamlNode(root)));
  }

  // take the sweep out: the rest is the base config
  YAML::Node sweep_node;
  for (auto it = root.begin(); it != root.end(); ++it) {
    if (it->first.Scalar() == "sweep") sweep_node.reset(it->second);
  }
  if (sweep_node) root.remove("sweep");
  const YAML::Node& base_node = root;
  core::LoadYamlNode(base_node, file_name, "", &experiment.base);

  const std::vector<std::string> sweepable = SweepablePaths();
  for (const std::string& path : experiment.base.report.group_by) {
    if (std::find(sweepable.begin(), sweepable.end(), path) == sweepable.end()) {
      core::ThrowConfigErrorAt(
          file_name, MarkOf(base_node, "report.group_by"), "report.group_by",
          fmt::format("expected config paths (see `rpd list config`); got '{}'", path));
    }
  }
  std::vector<YAML::Node> sweep_values;  // per path, the sequence node
  if (sweep_node && !sweep_node.IsNull()) {
    if (!sweep_node.IsMap()) {
      core::ThrowConfigErrorAt(
          file_name, sweep_node.Mark(), "sweep",
          fmt::format("expected a map of config path to list of values; got {}",
                      core::DescribeYamlNode(sweep_node)));
    }
    for (auto it = sweep_node.begin(); it != sweep_node.end(); ++it) {
      const std::string path = it->first.Scalar();
      const std::string where = "sweep." + path;
      if (std::find(sweepable.begin(), sweepable.end(), path) == sweepable.end()) {
        core::ThrowConfigErrorAt(file_name, it->first.Mark(), where,
                                 "unknown config path; see `rpd list config` for the valid paths");
      }
      if (path == "name" || path == "seed" || path == "trials") {
        core::ThrowConfigErrorAt(file_name, it->first.Mark(), where,
                                 "expected a config path other than name, seed or trials");
      }
      for (const auto& [done, values] : experiment.sweep) {
        if (done == path)
          core::ThrowConfigErrorAt(file_name, it->first.Mark(), where, "duplicate key");
      }
      if (!it->second.IsSequence() || it->second.size() == 0) {
        core::ThrowConfigErrorAt(file_name, it->second.Mark(), where,
                                 fmt::format("expected a non-empty list of values; got {}",
                                             core::DescribeYamlNode(it->second)));
      }
      std::vector<std::string> values;
      for (std::size_t i = 0; i < it->second.size(); ++i) values.push_back(YamlText(it->second[i]));
      experiment.sweep.emplace_back(path, values);
      sweep_values.push_back(it->second);
    }
  }

  // expand the grid, the last path varying fastest
  std::set<std::string> checked_inputs;
  std::size_t total = 1;
  for (const auto& [path, values] : experiment.sweep) total *= values.size();
  for (std::size_t cell_index = 0; cell_index < total; ++cell_index) {
    Cell cell;
    cell.index = static_cast<int>(cell_index);
    YAML::Node node = YAML::Clone(base_node);
    std::vector<std::size_t> index(experiment.sweep.size());
    std::size_t rest = cell_index;
    for (std::size_t p = experiment.sweep.size(); p-- > 0;) {
      index[p] = rest % experiment.sweep[p].second.size();
      rest /= experiment.sweep[p].second.size();
    }
    std::vector<std::string> key_parts;
    std::vector<std::pair<std::string, YAML::Mark>> swept;
    for (std::size_t p = 0; p < experiment.sweep.size(); ++p) {
      const auto& [path, values] = experiment.sweep[p];
      swept.emplace_back(path, sweep_values[p][index[p]].Mark());
      SetPath(node, path, sweep_values[p][index[p]]);
      cell.parameters.emplace_back(path, values[index[p]]);
      key_parts.push_back(path + "=" + values[index[p]]);
    }
    cell.key = key_parts.empty() ? "base" : fmt::format("{}", fmt::join(key_parts, " "));
    // values keep their marks, so a bad value is reported where it was written; a check that
    // fails at a section the sweep created (no mark: `corrections.reviewed` swept without a
    // `corrections:` section) is reported at the swept value that made the cell
    try {
      core::LoadYamlNode(node, file_name, "", &cell.config);
    } catch (const ConfigError& e) {
      const std::string message = e.what();
      const std::string prefix = file_name + ": ";
      if (swept.empty() || message.rfind(prefix, 0) != 0) throw;
      const std::string rest = message.substr(prefix.size());
      std::size_t blame = 0;
      for (std::size_t p = 0; p < swept.size(); ++p) {
        const std::string& path = swept[p].first;
        const std::string section = path.substr(0, path.find('.'));
        if (rest.rfind(section + ".", 0) == 0 || rest.rfind(path + ":", 0) == 0) {
          blame = p;
          break;
        }
      }
      core::ThrowConfigErrorAt(file_name, swept[blame].second, "sweep." + swept[blame].first,
                               fmt::format("in the cell {}: {}", cell.key, rest));
    }
    CheckInputFiles(cell.config, base_node, swept, file_name, &checked_inputs);
    cell.resolved_yaml = core::SaveYamlString(cell.config);
    experiment.cells.push_back(std::move(cell));
  }
  return experiment;
}

Experiment LoadExperiment(const std::string& path) {
  return ParseExperiment(core::ReadFile(path), path);
}

}  // namespace rpd::experiment
