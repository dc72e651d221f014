#pragma once

// Labelled test worlds (DESIGN.md section 11): drawn from a scenario's variation ranges and
// labelled feasible or not by checking their geometry; a folder of them on disk.
//   in:  a scenario (world::Scenario), its task (TaskGoal), a count and a world seed; or a folder;
//   out: LabelledWorld values (name "world<i>", the world, the label and its reason); the folder
//        DIR/world<i>.yaml (world files, datasets/README.md) + DIR/labels.yaml (below).
// Used by the experiment pipeline (a trial's worlds: its world seed, experiment::TrialWorldSeed),
// `rpd worlds` (the same worlds from --seed) and `rpd execute --worlds DIR`.
//
//   DIR/labels.yaml
//     scenario: paper_case        # the scenario the worlds were drawn from
//     seed: 8530203716424187817   # the world seed
//     worlds:
//       - {file: world0.yaml, feasible: true, reason: ""}
//       - {file: world1.yaml, feasible: false, reason: "shelf9 is blocked by distractor1"}

#include <cstdint>
#include <string>
#include <vector>

#include "framework/core/yaml_archive.h"
#include "framework/execution/scoring.h"
#include "framework/language/condition.h"
#include "framework/world/scenario.h"

namespace rpd::execution {

/// Worlds 0..count-1 of `world_seed` (world::DrawTestWorld), each labelled by GoalFeasible with the
/// scenario's enabling objects (world::Scenario::EnablingObjects) as movable blockers, counting
/// for the goal's variables only the objects the intention's criteria select (or already in
/// their goal place: GoalObjectEligibility; a stray cylinder standing in bin_a is not one of
/// "the cylinders on the tray" that sorting's goal asks for in bin_b). Throws
/// what world::SampleTestWorld throws.
std::vector<LabelledWorld> DrawTestWorlds(const world::Scenario& scenario,
                                          const language::Condition& goal, int count,
                                          std::uint64_t world_seed);

/// One entry of DIR/labels.yaml.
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

/// DIR/labels.yaml.
struct WorldLabels {
  std::string scenario;    ///< the scenario the worlds were drawn from
  std::uint64_t seed = 0;  ///< the world seed
  std::vector<WorldLabel> worlds;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("scenario", &scenario);
    a->Visit("seed", &seed, core::Doc{"the world seed the worlds were drawn with"});
    a->Visit("worlds", &worlds);
  }
};

/// Writes DIR/NAME.yaml for every world and DIR/labels.yaml (the folder is created; every file
/// atomically). Throws rpd::IoError.
void SaveLabelledWorlds(const std::vector<LabelledWorld>& worlds, const std::string& scenario,
                        std::uint64_t world_seed, const std::string& dir);

/// The worlds of DIR: the files listed in DIR/labels.yaml in its order, with their labels, then
/// every other DIR/*.yaml in name order, unlabelled. Throws what the readers throw (IoError,
/// ParseError, ConfigError with file:line:col).
std::vector<LabelledWorld> LoadLabelledWorlds(const std::string& dir);

}  // namespace rpd::execution
