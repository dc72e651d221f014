#include "framework/execution/test_worlds.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/core/safe_path.h"
#include "framework/world/test_world.h"
#include "framework/world/world_file.h"

namespace rpd::execution {

namespace fs = std::filesystem;

std::vector<LabelledWorld> DrawTestWorlds(const world::Scenario& scenario,
                                          const language::Condition& goal, int count,
                                          std::uint64_t world_seed) {
  const std::vector<std::string> blockers = scenario.EnablingObjects();
  std::vector<LabelledWorld> worlds;
  for (int i = 0; i < count; ++i) {
    LabelledWorld w{world::TestWorldName(i), world::DrawTestWorld(scenario, world_seed, i),
                    std::nullopt, ""};
    // counted: the objects the task is about (the intention's selection criteria)
    w.feasible = GoalFeasible(w.world, goal, blockers, {}, &w.reason,
                              GoalObjectEligibility(scenario, goal, w.world));
    if (*w.feasible) w.reason.clear();
    worlds.push_back(std::move(w));
  }
  return worlds;
}

void SaveLabelledWorlds(const std::vector<LabelledWorld>& worlds, const std::string& scenario,
                        std::uint64_t world_seed, const std::string& dir) {
  // every file goes inside `dir`, checked before anything is written (core/safe_path.h)
  const std::string labels_path = core::JoinUnder(dir, "labels.yaml", "the worlds folder");
  std::vector<std::string> paths;
  for (const LabelledWorld& w : worlds) {
    paths.push_back(core::JoinUnder(dir, w.name + ".yaml", "the worlds folder"));
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("{}: cannot create the folder: {}", dir, ec.message()));
  WorldLabels labels;
  labels.scenario = scenario;
  labels.seed = world_seed;
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    const LabelledWorld& w = worlds[i];
    WorldLabel l;
    l.file = w.name + ".yaml";
    l.feasible = w.feasible.value_or(true);
    l.reason = w.reason;
    world::SaveWorldFile(w.world, paths[i]);
    labels.worlds.push_back(std::move(l));
  }
  core::SaveYamlFile(labels, labels_path);
}

std::vector<LabelledWorld> LoadLabelledWorlds(const std::string& dir) {
  if (!fs::is_directory(dir)) throw IoError(fmt::format("{}: not a folder", dir));
  const fs::path labels_path = fs::path(dir) / "labels.yaml";
  WorldLabels labels;
  if (fs::exists(labels_path)) labels = core::LoadYamlFile<WorldLabels>(labels_path.string());
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string f = entry.path().filename().string();
    if (entry.path().extension() == ".yaml" && f != "labels.yaml") files.push_back(f);
  }
  std::sort(files.begin(), files.end());
  std::vector<LabelledWorld> out;
  const auto load = [&](const std::string& f) {
    return LabelledWorld{fs::path(f).stem().string(),
                         world::LoadWorldFile((fs::path(dir) / f).string()), std::nullopt, ""};
  };
  for (const WorldLabel& l : labels.worlds) {
    if (std::find(files.begin(), files.end(), l.file) == files.end()) {
      throw IoError(
          fmt::format("{}: lists {}, which is not in {}", labels_path.string(), l.file, dir));
    }
    LabelledWorld w = load(l.file);
    w.feasible = l.feasible;
    w.reason = l.reason;
    out.push_back(std::move(w));
  }
  for (const std::string& f : files) {
    const bool listed = std::any_of(labels.worlds.begin(), labels.worlds.end(),
                                    [&](const WorldLabel& l) { return l.file == f; });
    if (!listed) out.push_back(load(f));
  }
  return out;
}

}  // namespace rpd::execution
