#pragma once

// DIR/labels.yaml of `rpd worlds`, read back by `rpd execute --worlds DIR`: for each drawn world
// whether the scenario's goal can be reached in it (execution::GoalFeasible), and why not.

#include <string>
#include <vector>

#include "framework/core/yaml_archive.h"

namespace rpd::cli {

struct WorldLabel {
  std::string file;  ///< the world file's name inside DIR
  bool feasible = true;
  std::string reason;  ///< why the goal cannot be reached (empty when feasible)

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("file", &file, core::Required{});
    a->Visit("feasible", &feasible);
    a->Visit("reason", &reason);
  }
};

struct WorldLabels {
  std::string scenario;  ///< the scenario the worlds were drawn from
  std::vector<WorldLabel> worlds;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("scenario", &scenario);
    a->Visit("worlds", &worlds);
  }
};

}  // namespace rpd::cli
