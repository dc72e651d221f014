// rpd valii run PROGRAM.v2 --world W [--goal TEXT | --scenario S] [--robot URDF] [--symbolic]
//   Reads a VAL II program (the subset language::ValIITranslator writes: language/valii.h) and
//   runs it from world W (a world file, or a scenario file: its initial world) on the simulated
//   PUMA (execution::RunValII; --symbolic: on the world model with IK checks). Prints
//   `outcome: CLASS[ : reason]`, `path: ... m`, `time: ... s`, then the final world's relations,
//   one per line. The outcome is judged against the goal (--goal, or the scenario's task,
//   execution::TaskGoal; none: `true`, so a program that runs to its end succeeds). Exit 0 when
//   the program ran (whatever its outcome), 2 for a program outside the subset
//   (FILE:LINE:COL) or other bad input.

#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "framework/cli/command_registry.h"
#include "framework/core/error.h"
#include "framework/demo/generate.h"
#include "framework/execution/execution.h"
#include "framework/language/text_format.h"
#include "framework/language/valii.h"
#include "framework/robot/robot_model.h"
#include "framework/world/relations.h"
#include "framework/world/scenario.h"
#include "framework/world/world_file.h"

namespace rpd::cli {
namespace {

void AddValIICommands(CLI::App& app) {
  auto* cmd = app.add_subcommand("valii", "VAL II programs: run one on the simulated PUMA");
  cmd->require_subcommand(1);
  auto* run = cmd->add_subcommand("run", "run a VAL II program from a world");
  static std::string program_path, world_path, goal_text, scenario_path;
  static std::string robot_path = "robots/puma260/puma260.urdf";
  static bool symbolic = false;
  run->add_option("PROGRAM", program_path, "VAL II program (.v2)")->required();
  run->add_option("--world", world_path, "world file, or a scenario file (its initial world)")
      ->required();
  auto* g = run->add_option("--goal", goal_text, "goal condition the outcome is judged by");
  auto* s = run->add_option("--scenario", scenario_path,
                            "judge the outcome by this scenario's task (a name or a file)");
  g->excludes(s);
  run->add_option("--robot", robot_path, "robot URDF (default robots/puma260/puma260.urdf)");
  run->add_flag("--symbolic", symbolic,
                "run on the world model with IK checks instead of the simulated PUMA");
  run->callback([] {
    const language::ValIIProgram program = language::LoadValII(program_path);
    const world::World w = world::IsScenarioFile(world_path) ? world::LoadScenario(world_path).world
                                                             : world::LoadWorldFile(world_path);
    language::Condition goal = language::Condition::True();
    if (!goal_text.empty()) goal = language::ParseCondition(goal_text, "--goal");
    if (!scenario_path.empty()) {
      goal = execution::TaskGoal(world::LoadScenario(demo::ResolveScenarioPath(scenario_path)));
    }
    const robot::RobotModel robot = robot::LoadRobotModel(demo::ResolveDataPath(robot_path));
    execution::ExecutionOptions o;
    o.robot = &robot;
    o.simulate = !symbolic;
    const execution::ExecutionOutcome r = execution::RunValII(program, w, goal, o);
    std::printf("outcome: %s%s%s\n", std::string(execution::OutcomeClassName(r.outcome)).c_str(),
                r.reason.empty() ? "" : " : ", r.reason.c_str());
    std::printf("path: %.3f m\ntime: %.2f s\n", r.path_length, r.execution_time);
    std::printf("relations:\n");
    for (const world::Fact& f : world::ExtractRelations(r.final_world)) {
      std::printf("  %s\n", world::FormatFact(f).c_str());
    }
  });
}

RPD_REGISTER_COMMANDS(AddValIICommands);

}  // namespace
}  // namespace rpd::cli
