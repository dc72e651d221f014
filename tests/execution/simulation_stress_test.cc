// Simulated execution ends in every drawn world of every suite scenario (issue 14; the bounded
// CTest of bench/execution/sim_stress.sh, which runs 200 worlds per scenario from generated
// demonstrations): a plan is induced from each scenario's script with the perfect oracle, a few
// worlds are drawn, and each runs on the simulated PUMA to a classified outcome within seconds.

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "framework/core/random.h"
#include "framework/dialog/session.h"
#include "framework/execution/execution.h"
#include "framework/induction/bo_sequence.h"
#include "framework/induction/induce.h"
#include "framework/induction/knowledge_base.h"
#include "framework/world/scenario.h"
#include "framework/world/test_world.h"
#include "oracles/perfect_oracle.h"

namespace rpd::execution {
namespace {

const robot::RobotModel& Puma() {
  static const robot::RobotModel m =
      robot::LoadRobotModel(std::string(RPD_SOURCE_DIR) + "/robots/puma260/puma260.urdf");
  return m;
}

TEST(ExecutionSimulationStressTest, DrawnWorldsOfEverySuiteScenarioEnd) {
  std::uint64_t seed = 5;
  if (const char* env = std::getenv("RPD_TEST_SEED")) seed = std::strtoull(env, nullptr, 10);
  std::printf("RPD_TEST_SEED=%llu\n", static_cast<unsigned long long>(seed));
  constexpr int kWorlds = 3;
  for (const std::string name :
       {"paper_case", "sorting", "stacking", "pallet", "kitting", "clear_table"}) {
    const world::Scenario s =
        world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/" + name + ".yaml");
    oracles::PerfectOracle perfect(s, {});
    dialog::Session session(perfect);
    const induction::InductionResult induced =
        induction::Induce(s.world, induction::GroundTruthFromScenario(s), session);
    ASSERT_TRUE(induced.ok) << name << ": " << induced.reason;
    const ExecutablePlan plan =
        FromStored(induction::MakeStoredPlan(induced.plan, s.world, name, s.name()));
    std::vector<LabelledWorld> worlds;
    for (int i = 1; i <= kWorlds; ++i) {
      const std::string w = fmt::format("world_{:04d}", i);
      core::RandomGenerator rng = core::DeriveStream(seed, w, "test_world");
      worlds.push_back({w, world::SampleTestWorld(s, rng), std::nullopt, ""});
    }
    ExecutionOptions o;
    o.simulate = true;
    o.robot = &Puma();
    o.seed = seed;
    std::vector<ExecutionOutcome> outcomes;
    EvaluatePlans({plan}, worlds, TaskGoal(s), o, &outcomes);
    ASSERT_EQ(outcomes.size(), worlds.size());
    for (size_t i = 0; i < outcomes.size(); ++i) {
      const ExecutionOutcome& r = outcomes[i];
      std::printf("%s %s: %s (%.2f s wall, %.1f s simulated) %s\n", name.c_str(),
                  worlds[i].name.c_str(), std::string(OutcomeClassName(r.outcome)).c_str(),
                  r.wall_time, r.execution_time, r.reason.c_str());
      EXPECT_LT(r.wall_time, 10.0) << name << " " << worlds[i].name;
      EXPECT_EQ(r.succeeded, r.outcome == OutcomeClass::kSucceeded);
      EXPECT_EQ(r.reason.empty(), r.outcome == OutcomeClass::kSucceeded) << r.reason;
    }
  }
}

}  // namespace
}  // namespace rpd::execution
