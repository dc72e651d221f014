// Simulated execution always ends with a classified outcome (issue 14): the two paper_case worlds
// whose execution never ended (tests/data/execution/never_ending/README.md), and the robot's
// budgets mapped to simulation_failed with the status and the move in the reason.

#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/execution/execution.h"
#include "framework/induction/knowledge_base.h"
#include "framework/world/scenario.h"
#include "framework/world/world_file.h"

namespace rpd::execution {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kData = std::string(RPD_SOURCE_DIR) + "/tests/data/execution/never_ending";

const robot::RobotModel& Puma() {
  static const robot::RobotModel m =
      robot::LoadRobotModel(std::string(RPD_SOURCE_DIR) + "/robots/puma260/puma260.urdf");
  return m;
}

struct Case {
  std::vector<ExecutablePlan> plans = LoadPlans(induction::KnowledgeBase(kData + "/kb"));
  language::Condition goal = TaskGoal(
      world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/paper_case.yaml"));
  std::vector<LabelledWorld> worlds = {
      {"world_0001", world::LoadWorldFile(kData + "/world_0001.yaml"), true, ""},
      {"world_0016", world::LoadWorldFile(kData + "/world_0016.yaml"), true, ""}};
};

ExecutionOptions Simulated() {
  ExecutionOptions o;
  o.simulate = true;
  o.robot = &Puma();
  return o;  // seed 0, as `rpd execute` without --seed
}

TEST(ExecutionSimulationBudgetTest, WorldsThatNeverEndedEndWithAClassifiedOutcome) {
  const Case c;
  std::vector<ExecutionOutcome> outcomes;
  EvaluatePlans(c.plans, c.worlds, c.goal, Simulated(), &outcomes);
  ASSERT_EQ(outcomes.size(), 2u);
  for (size_t i = 0; i < outcomes.size(); ++i) {
    const ExecutionOutcome& r = outcomes[i];
    std::printf("%s: %s (%.3f s wall, %.2f s simulated): %s\n", c.worlds[i].name.c_str(),
                std::string(OutcomeClassName(r.outcome)).c_str(), r.wall_time, r.execution_time,
                r.reason.c_str());
    // they ended ik_unreachable ("depart to (...): the straight line leaves the arm's
    // configuration ... joint 'joint5' at its upper limit") until the transfer's configuration
    // was chosen for the depart after it (TransferIk); now the depart is followed to its end
    EXPECT_EQ(r.outcome, OutcomeClass::kSucceeded) << r.reason;
    EXPECT_LT(r.wall_time, 5.0);
  }
}

// A budget that runs out is simulation_failed, with the robot's status and the move it stopped.
TEST(ExecutionSimulationBudgetTest, ExhaustedBudgetIsSimulationFailedNamingTheMove) {
  const Case c;
  ExecutionOptions o = Simulated();
  o.simulation.time_budget = 0.5;
  const ExecutionOutcome r = ExecuteInWorld(c.plans, c.worlds[0].world, c.goal, o);
  std::printf("%s: %s\n", std::string(OutcomeClassName(r.outcome)).c_str(), r.reason.c_str());
  EXPECT_EQ(r.outcome, OutcomeClass::kSimulationFailed);
  EXPECT_THAT(r.reason, StartsWith("budget_exceeded: transfer to ("));
  EXPECT_THAT(r.reason, HasSubstr("time_budget"));
  EXPECT_LE(r.execution_time, 0.5 + 1e-9);
}

// Wherever the budget ends (during a move, a grip or an ungrip) the run stops there, classified.
TEST(ExecutionSimulationBudgetTest, BudgetEndingAnywhereStopsTheRunThere) {
  const Case c;
  std::set<std::string> where;
  for (double budget = 0.5; budget <= 3.0; budget += 0.125) {
    ExecutionOptions o = Simulated();
    o.simulation.time_budget = budget;
    const ExecutionOutcome r = ExecuteInWorld(c.plans, c.worlds[0].world, c.goal, o);
    EXPECT_EQ(r.outcome, OutcomeClass::kSimulationFailed) << budget << ": " << r.reason;
    EXPECT_THAT(r.reason, StartsWith("budget_exceeded: ")) << budget;
    EXPECT_LE(r.execution_time, budget + 1e-9);
    std::printf("%.3f s: %s\n", budget, r.reason.c_str());
    const std::string rest = r.reason.substr(std::string("budget_exceeded: ").size());
    where.insert(rest.substr(0, rest.find_first_of(" :")));
  }
  std::string list;
  for (const std::string& w : where) list += w + " ";
  std::printf("the budget ended in: %s\n", list.c_str());
  EXPECT_TRUE(where.count("transfer") && where.count("approach") && where.count("grip")) << list;
}

}  // namespace
}  // namespace rpd::execution
