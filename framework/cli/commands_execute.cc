// rpd execute --plan PLAN (--world WORLD | --worlds DIR) (--goal TEXT | --scenario FILE)
//             [--select greedy|cost] [--instantiate random|first|cheapest] [--simulate]
//             [--seed N] [--robot URDF] [--valii OUT.v2]
//   PLAN: a knowledge-base folder (every plan is a candidate) or one of its NAME.plan files.
//   Prints one line per world (outcome class, plan, reason, path length, time) and the aggregate;
//   --valii writes the VAL II program of the (last) world: with --simulate the text that ran on
//   the PUMA (execution::RunValII), else the executed program translated.
// rpd worlds --scenario FILE --count N --seed K --out DIR
//   Draws worlds 0..N-1 of world seed K (DIR/world0.yaml, ...: execution::DrawTestWorlds, the
//   draw an experiment trial with world seed K scores on) and DIR/labels.yaml, which says for
//   each world whether the scenario's goal can be reached in it (execution::GoalFeasible, checked
//   on the world's geometry).

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include "framework/cli/command_registry.h"
#include "framework/cli/settings.h"
#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/core/yaml_archive.h"
#include "framework/demo/generate.h"
#include "framework/execution/execution.h"
#include "framework/language/text_format.h"
#include "framework/world/scenario.h"
#include "framework/world/world_file.h"

namespace rpd::cli {
namespace {

// `rpd execute --set simulation.KEY=VALUE`: the simulated robot's options (robot::SimulationConfig,
// dotted keys for nested ones), read strictly: an unknown key or a bad value names the key
struct SimulationSettings {
  robot::SimulationConfig simulation;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("simulation", &simulation, core::Doc{"the simulated robot (robot::SimulationConfig)"});
  }
};

robot::SimulationConfig SimulationFromSets(const std::vector<std::string>& sets) {
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) continue;  // ApplySets names it: KEY=VALUE expected
    const std::string key = s.substr(0, eq);
    if (key.rfind("simulation.", 0) != 0 || key.size() == std::string("simulation.").size()) {
      throw ConfigError(fmt::format(
          "--set '{}': expected a key simulation.NAME (an option of the simulated robot, "
          "robot::SimulationConfig); got '{}'",
          s, key));
    }
  }
  YAML::Node root(YAML::NodeType::Map);
  ApplySets(sets, root);
  YAML::Emitter out;
  out << root;
  return core::LoadYamlString<SimulationSettings>(out.c_str(), "--set").simulation;
}

void AddExecuteCommands(CLI::App& app) {
  auto* cmd = app.add_subcommand("execute", "select, instantiate and execute plans in test worlds");
  static std::string plan_path, world_path, worlds_dir, goal_text, scenario_path, valii_path;
  static std::string select = "greedy", instantiate = "random";
  static std::string robot_path = "robots/puma260/puma260.urdf";
  static bool simulate = false;
  static std::uint64_t seed = 0;
  static std::vector<std::string> sets;
  cmd->add_option("--plan", plan_path, "knowledge-base folder or one of its .plan files")
      ->required();
  auto* w1 = cmd->add_option("--world", world_path, "one world file");
  auto* w2 = cmd->add_option("--worlds", worlds_dir, "a folder of world files (rpd worlds)");
  w1->excludes(w2);
  cmd->add_option("--goal", goal_text, "goal condition (planning-language text, mm)");
  cmd->add_option("--scenario", scenario_path,
                  "take the goal from this scenario's intention (a name or a file)");
  cmd->add_option("--select", select,
                  fmt::format("{}", fmt::join(execution::SelectionPolicyNames(), " | ")))
      ->check(CLI::IsMember(execution::SelectionPolicyNames()));
  cmd->add_option("--instantiate", instantiate,
                  fmt::format("{}", fmt::join(execution::InstantiationPolicyNames(), " | ")))
      ->check(CLI::IsMember(execution::InstantiationPolicyNames()));
  cmd->add_flag("--simulate", simulate, "run on the Simbody PUMA (default: world model only)");
  cmd->add_option("--seed", seed, "seed of the random instantiation");
  cmd->add_option("--set", sets,
                  "with --simulate: an option of the simulated robot, simulation.KEY=VALUE "
                  "(robot::SimulationConfig: simulation.effort_limits=true, "
                  "simulation.integrator=RungeKuttaMerson, simulation.time_budget=60, ...)")
      ->needs("--simulate");
  cmd->add_option("--robot", robot_path, "robot URDF");
  cmd->add_option("--valii", valii_path, "write the VAL II program here");
  cmd->callback([] {
    if (world_path.empty() && worlds_dir.empty()) {
      throw ConfigError("execute: expected --world or --worlds; got neither");
    }
    if (goal_text.empty() == scenario_path.empty()) {
      throw ConfigError("execute: expected exactly one of --goal and --scenario");
    }
    const language::Condition goal =
        goal_text.empty()
            ? execution::TaskGoal(world::LoadScenario(demo::ResolveScenarioPath(scenario_path)))
            : language::ParseCondition(goal_text, "--goal");
    std::vector<execution::ExecutablePlan> plans;
    namespace fs = std::filesystem;
    if (fs::is_directory(plan_path)) {
      plans = execution::LoadPlans(induction::KnowledgeBase(plan_path));
    } else {
      const fs::path p(plan_path);
      const std::string dir = p.parent_path().empty() ? "." : p.parent_path().string();
      if (!fs::exists(p)) throw ConfigError(fmt::format("--plan: no such file: {}", plan_path));
      if (!fs::exists(fs::path(dir) / "index.yaml")) {
        throw ConfigError(fmt::format(
            "--plan: {} is not in a knowledge base (no index.yaml in {}); execution needs the "
            "stored, objectified form: run `rpd induce ... --kb DIR` and pass DIR or "
            "DIR/NAME.plan",
            plan_path, dir));
      }
      const induction::KnowledgeBase kb(dir);
      const std::string name = p.stem().string();
      const induction::KnowledgeEntry* e = kb.Find(name);
      if (e == nullptr) {
        throw ConfigError(fmt::format("--plan: no plan named '{}' in the index of {}", name,
                                      dir + "/index.yaml"));
      }
      plans.push_back(execution::ExecutablePlan{kb.Load(name), *e});
    }
    std::vector<execution::LabelledWorld> worlds;
    if (!world_path.empty()) {
      worlds.push_back({fs::path(world_path).stem().string(), world::LoadWorldFile(world_path),
                        std::nullopt, ""});
    } else {
      worlds = execution::LoadLabelledWorlds(worlds_dir);
    }
    const robot::RobotModel robot = robot::LoadRobotModel(demo::ResolveDataPath(robot_path));
    execution::ExecutionOptions o;
    o.selection = execution::ParseSelectionPolicy(select);
    o.instantiation = execution::ParseInstantiationPolicy(instantiate);
    o.simulate = simulate;
    o.robot = &robot;
    if (!sets.empty()) o.simulation = SimulationFromSets(sets);
    o.seed = seed;
    std::vector<execution::ExecutionOutcome> outcomes;
    const execution::AggregateMetrics m =
        execution::EvaluatePlans(plans, worlds, goal, o, &outcomes);
    for (size_t i = 0; i < outcomes.size(); ++i) {
      const auto& r = outcomes[i];
      std::printf("%s: %s plan=%s groups=%zu needless=%d path=%.3f m time=%.2f s%s%s\n",
                  worlds[i].name.c_str(), std::string(OutcomeClassName(r.outcome)).c_str(),
                  r.plan.empty() ? "-" : r.plan.c_str(), r.sequenced.groups.size(),
                  r.needless_manipulations, r.path_length, r.execution_time,
                  r.reason.empty() ? "" : " : ", r.reason.c_str());
    }
    std::printf(
        "aggregate: worlds=%d applicable=%d succeeded=%d refused=%d correctly_refused=%d "
        "needless=%d mean_path=%.3f m mean_time=%.2f s\n",
        m.worlds, m.applicable, m.succeeded, m.refused, m.correctly_refused,
        m.needless_manipulations, m.mean_path_length, m.mean_execution_time);
    if (!valii_path.empty() && !outcomes.empty()) {
      // simulated: the text that ran on the PUMA; symbolic: the executed program translated
      const execution::ExecutionOutcome& last = outcomes.back();
      core::WriteFileAtomically(valii_path,
                                last.valii.empty()
                                    ? execution::ValIIProgram(last.sequenced.program, "rpdprogram")
                                    : last.valii);
    }
  });

  auto* worlds_cmd = app.add_subcommand("worlds", "draw labelled test worlds from a scenario");
  static std::string w_scenario, w_out;
  static int w_count = 10;
  static std::uint64_t w_seed = 0;
  worlds_cmd->add_option("--scenario", w_scenario, "scenario name or file")->required();
  worlds_cmd->add_option("--count", w_count, "number of worlds")
      ->required()
      ->check(CLI::Range(0, 1000000));
  worlds_cmd
      ->add_option("--seed", w_seed,
                   "world seed (an experiment trial's: `rpd table RESULTS --trials`)")
      ->required();
  worlds_cmd->add_option("--out", w_out, "output folder")->required();
  worlds_cmd->callback([] {
    const world::Scenario s = world::LoadScenario(demo::ResolveScenarioPath(w_scenario));
    const std::vector<execution::LabelledWorld> worlds =
        execution::DrawTestWorlds(s, execution::TaskGoal(s), w_count, w_seed);
    execution::SaveLabelledWorlds(worlds, s.name(), w_seed, w_out);
    int feasible = 0;
    for (const auto& w : worlds) feasible += w.feasible.value_or(false) ? 1 : 0;
    std::printf("%d worlds in %s (%d feasible)\n", w_count, w_out.c_str(), feasible);
  });
}

RPD_REGISTER_COMMANDS(AddExecuteCommands);

}  // namespace
}  // namespace rpd::cli
