// The plan check (framework/execution/plan_check.h: the induced plan executed on its
// demonstration's world model) and, through it, properties of the induction on every scenario and
// many seeds: the induced precondition holds in the demonstration's initial world, executing the
// plan there reaches the intention, and the dropped groups are never executed (so never needed).
// Seeds vary the demonstration (the BO positions jittered by up to 0.4 mm, as a demonstrator
// would) and the noisy oracle.

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>

#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/core/random.h"
#include "framework/dialog/session.h"
#include "framework/execution/plan_check.h"
#include "framework/induction/induce.h"
#include "framework/language/text_format.h"
#include "framework/world/relations.h"
#include "oracles/accept_all_oracle.h"
#include "oracles/noisy_oracle.h"
#include "oracles/perfect_oracle.h"

namespace rpd::execution {
namespace {

using induction::GroundTruthFromScenario;
using induction::GroupRole;
using induction::Induce;
using induction::InducedLoop;
using induction::InductionResult;
using trace::BoSequence;

std::vector<std::string> ScenarioFiles() {
  std::vector<std::string> out;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios")) {
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::uint64_t BaseSeed() {
  const char* env = std::getenv("RPD_TEST_SEED");
  const std::uint64_t seed = env ? std::strtoull(env, nullptr, 10) : 20240607;
  std::cout << "RPD_TEST_SEED=" << seed << "\n";
  return seed;
}

trace::BoSequence Jitter(trace::BoSequence sequence, core::RandomGenerator& rng) {
  auto& bos = sequence.bos;
  for (size_t i = 0; i < bos.size(); ++i) {
    bos[i].p_end_W.x() += core::Uniform(rng, -0.0004, 0.0004);
    bos[i].p_end_W.y() += core::Uniform(rng, -0.0004, 0.0004);
    if (i > 0) bos[i].p_start_W = bos[i - 1].p_end_W;
  }
  return sequence;
}

// `loop_may_overrun`: the oracle may accept a loop whose end condition does not stop it where the
// demonstration stopped (accept_all takes the proposed condition, which in `stacking` still holds
// for the tower's base block, so the loop goes on and moves it onto the top); the walk may then
// fail, but only after iterations the demonstration lacks
void ExpectProperties(const world::Scenario& s, const trace::BoSequence& bos,
                      dialog::Oracle& oracle, const std::string& label,
                      bool loop_may_overrun = false, int* overruns = nullptr,
                      int* refusals = nullptr) {
  SCOPED_TRACE(label);
  dialog::Session session(oracle);
  const InductionResult r = Induce(s.world, bos, session);
  // `refusals`: the oracle's answers may fail their checks (dialog.check_answers) past the last
  // re-ask; the induction then refuses with a clear reason, which is counted, not a failure
  if (refusals && !r.ok && r.reason.rfind("the dialog refused: ", 0) == 0) {
    ++*refusals;
    return;
  }
  ASSERT_TRUE(r.ok) << r.reason;
  const PlanCheck check = CheckPlan(r.plan, s.world);
  EXPECT_TRUE(check.precondition_holds) << induction::FormatPrecondition(r.plan);
  // the demonstration without its dropped groups reaches the intention: none is needed
  EXPECT_TRUE(check.reached_without_dropped) << check.without_dropped_reason;
  if (loop_may_overrun && !check.ok && check.loop_iterations_beyond_demonstration > 0) {
    if (overruns) ++*overruns;
    return;
  }
  EXPECT_TRUE(check.intention_reached)
      << check.reason << "\nplan: " << induction::FormatPlanOutline(r.plan)
      << "\nintention: " << language::FormatConjunction(r.plan.intention);
  EXPECT_TRUE(check.ok) << check.reason << "\n" << language::FormatPlanFile(r.plan.plans);
  for (int k : check.executed_groups) {
    EXPECT_NE(r.plan.roles[k], GroupRole::kSuperfluous) << "dropped group executed: " << k;
  }
  EXPECT_GE(r.plan.precondition.size(), 1u);
  EXPECT_GT(session.transcript().cost.questions, 0);
}

TEST(InductionPropertiesTest, EveryScenarioManySeeds) {
  const std::uint64_t base = BaseSeed();
  const auto files = ScenarioFiles();
  ASSERT_GE(files.size(), 4u);
  std::map<std::string, int> overruns;
  int noisy_runs = 0, noisy_refusals = 0;
  for (const auto& file : files) {
    const world::Scenario s = world::LoadScenario(file);
    const trace::BoSequence truth = GroundTruthFromScenario(s);
    for (int i = 0; i < 12; ++i) {
      const std::uint64_t seed = base + static_cast<std::uint64_t>(i);
      auto rng = core::DeriveStream(seed, s.name(), "jitter");
      const trace::BoSequence bos = i == 0 ? truth : Jitter(truth, rng);
      const std::string label = fmt::format("{} seed {}", s.name(), seed);
      oracles::PerfectOracle perfect(s, {});
      ExpectProperties(s, bos, perfect, label + " perfect");
      oracles::AcceptAllOracle accept_all;
      ExpectProperties(s, bos, accept_all, label + " accept_all", true, &overruns[s.name()]);
      oracles::NoisyOracleOptions no;
      no.seed = seed;
      no.key = s.name();
      no.error_rate = 0.2;
      no.flip_variables = false;  // variables may change what a branch condition means
      oracles::NoisyOracle noisy(s, {}, no);
      ExpectProperties(s, bos, noisy, label + " noisy", true, &overruns[s.name()], &noisy_refusals);
      ++noisy_runs;
    }
  }
  std::cout << "noisy oracle (error rate 0.2): " << noisy_refusals << " of " << noisy_runs
            << " dialogs refused after their re-asks\n";
  // a refusal needs an answer to fail its check on every re-ask: rare at this error rate
  EXPECT_LE(noisy_refusals * 4, noisy_runs);
  for (const auto& [name, n] : overruns) {
    std::cout << name << ": " << n << " plans whose loop ran past the demonstration and failed\n";
  }
  EXPECT_EQ(overruns["paper_case"], 0);
  EXPECT_EQ(overruns["sorting"], 0);
  EXPECT_EQ(overruns["pallet"], 0);
  EXPECT_EQ(overruns["kitting"], 0);
  EXPECT_EQ(overruns["clear_table"], 0);
}

// The noisy oracle also turning constants into variables at random: a variable may change what a
// branch condition or a criterion means, so the plan need not reach the intention. What must
// hold: the induction either gives a plan or refuses with a clear error (never a crash), and a
// plan is a valid plan file that round-trips through the text format and can be checked on the
// world model without an exception.
TEST(InductionPropertiesTest, NoisyOracleFlippingVariablesGivesValidPlansOrClearRefusals) {
  const std::uint64_t base = BaseSeed();
  int plans = 0, refusals = 0, reached = 0;
  for (const auto& file : ScenarioFiles()) {
    const world::Scenario s = world::LoadScenario(file);
    const trace::BoSequence bos = GroundTruthFromScenario(s);
    for (int i = 0; i < 8; ++i) {
      const std::uint64_t seed = base + static_cast<std::uint64_t>(i);
      SCOPED_TRACE(fmt::format("{} seed {}", s.name(), seed));
      oracles::NoisyOracleOptions no;
      no.seed = seed;
      no.key = s.name();
      no.error_rate = 0.2;
      no.flip_variables = true;
      oracles::NoisyOracle noisy(s, {}, no);
      dialog::Session session(noisy);
      InductionResult r;
      try {
        r = Induce(s.world, bos, session);
      } catch (const Error& e) {
        ++refusals;
        EXPECT_FALSE(std::string(e.what()).empty());
        continue;
      }
      if (!r.ok && r.reason.rfind("the dialog refused: ", 0) == 0) {
        ++refusals;  // an answer still failed its check after the last re-ask: a clear refusal
        continue;
      }
      ASSERT_TRUE(r.ok) << r.reason;  // ground-truth BOs always group and trace
      ++plans;
      EXPECT_TRUE(language::Validate(r.plan.plans).empty())
          << language::FormatPlanFile(r.plan.plans);
      const std::string text = language::FormatPlanFile(r.plan.plans);
      EXPECT_EQ(language::FormatPlanFile(language::ParsePlanFile(text, "plan.txt")), text);
      PlanCheck check;
      EXPECT_NO_THROW(check = CheckPlan(r.plan, s.world));
      if (check.ok) ++reached;
      for (int k : check.executed_groups) EXPECT_NE(r.plan.roles[k], GroupRole::kSuperfluous);
    }
  }
  std::cout << "flip_variables: " << plans << " plans (" << reached << " reach the intention), "
            << refusals << " refusals\n";
  EXPECT_GT(plans, 0);
}

TEST(InductionPropertiesTest, PalletGivesALoopWithTheOraclesEndCondition) {
  const world::Scenario s =
      world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/pallet.yaml");
  oracles::PerfectOracle oracle(s, {});
  dialog::Session session(oracle);
  const InductionResult r = Induce(s.world, GroundTruthFromScenario(s), session);
  ASSERT_TRUE(r.ok) << r.reason;
  std::cout << language::FormatPlanFile(r.plan.plans);
  ASSERT_EQ(r.plan.loops.size(), 1u);
  const InducedLoop& loop = r.plan.loops[0];
  EXPECT_EQ(loop.groups, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(loop.kind, "while");
  EXPECT_EQ(loop.condition, language::ParseCondition(
                                "on(?c,tray) ^ type(?c,cube) ^ type(?s,slot) ^ not in(?x,?s)"));
  // the body is one generalized group: its object is a variable
  ASSERT_EQ(r.plan.main().body.size(), 1u);
  const language::Operator& w = r.plan.main().body[0];
  EXPECT_EQ(w.kind, language::Operator::Kind::kWhile);
  ASSERT_EQ(w.body.size(), 1u);
  const language::Operator* body = r.plan.plans.Find(w.body[0].name);
  ASSERT_NE(body, nullptr);
  bool grip_on_variable = false;
  for (const auto& op : body->body) {
    if (op.kind == language::Operator::Kind::kBasic && op.basic.kind == trace::BoKind::kGrip) {
      grip_on_variable = op.basic.object && op.basic.object->is_variable();
    }
  }
  EXPECT_TRUE(grip_on_variable);
  EXPECT_EQ(r.plan.plans.plans.size(), 2u);  // the plan and the one generalized group
  EXPECT_TRUE(CheckPlan(r.plan, s.world).ok);
}

std::string Slot(const world::World& w, const std::string& object) {
  for (const auto& c : w.Compartments()) {
    if (world::IsIn(w, object, c.compartment->name)) return c.compartment->name;
  }
  return "";
}

// The pallet loop runs until its end condition stops it: in the demonstration's world a fourth
// cube (cub4) is still on the tray, so the loop goes on past the three demonstrated iterations
// and puts it into the next free slot; with exactly the demonstrated cubes it stops after three;
// a bound below the iterations needed fails the check.
TEST(PlanCheckTest, LoopsRunUntilTheirEndCondition) {
  const std::string path = std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/pallet.yaml";
  const world::Scenario s = world::LoadScenario(path);
  oracles::PerfectOracle oracle(s, {});
  dialog::Session session(oracle);
  const InductionResult r = Induce(s.world, GroundTruthFromScenario(s), session);
  ASSERT_TRUE(r.ok) << r.reason;
  {
    const PlanCheck check = CheckPlan(r.plan, s.world);
    EXPECT_TRUE(check.ok) << check.reason;
    EXPECT_EQ(check.loop_iterations, 4);
    EXPECT_EQ(check.loop_iterations_beyond_demonstration, 1);
    EXPECT_EQ(Slot(check.final_world, "cub1"), "slot1");
    EXPECT_EQ(Slot(check.final_world, "cub3"), "slot3");
    EXPECT_EQ(Slot(check.final_world, "cub4"), "slot4");
  }
  {
    std::string text = core::ReadFile(path);
    const std::string cub4 =
        "    - {name: cub4, type: cube, box: [0.02, 0.02, 0.02], position: [0.22, 0.22, 0.46]}\n";
    ASSERT_NE(text.find(cub4), std::string::npos);
    text.erase(text.find(cub4), cub4.size());
    const world::Scenario three = world::LoadScenarioString(text, "pallet_three.yaml");
    const PlanCheck check = CheckPlan(r.plan, three.world);
    EXPECT_TRUE(check.ok) << check.reason;
    EXPECT_EQ(check.loop_iterations, 3);
    EXPECT_EQ(check.loop_iterations_beyond_demonstration, 0);
  }
  {
    PlanCheckOptions bounded;
    bounded.max_loop_iterations = 3;
    const PlanCheck check = CheckPlan(r.plan, s.world, bounded);
    EXPECT_FALSE(check.ok);
    EXPECT_EQ(check.reason,
              "while on(?c,tray) ^ type(?c,cube) ^ type(?s,slot) ^ not in(?x,?s): the loop did "
              "not end within 3 iterations");
  }
}

// accept_all takes the proposed end condition of stacking's loop, "a block on the tray": it still
// holds for the tower's base, so the loop goes on and puts b1 onto the tower's top; the check says
// so (the perfect oracle's condition, "a free block on the tray", stops the loop)
TEST(PlanCheckTest, AnEndConditionThatDoesNotStopTheLoopFailsTheCheck) {
  const world::Scenario s =
      world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/stacking.yaml");
  oracles::AcceptAllOracle accept_all;
  dialog::Session session(accept_all);
  const InductionResult r = Induce(s.world, GroundTruthFromScenario(s), session);
  ASSERT_TRUE(r.ok) << r.reason;
  ASSERT_EQ(r.plan.loops.size(), 1u);
  const PlanCheck check = CheckPlan(r.plan, s.world);
  EXPECT_FALSE(check.ok);
  EXPECT_EQ(check.loop_iterations_beyond_demonstration, 1);
  EXPECT_EQ(check.reason, "the intention does not hold at the end");
  EXPECT_FALSE(world::IsOn(check.final_world, "b1", "tray"));
  oracles::PerfectOracle perfect(s, {});
  dialog::Session perfect_session(perfect);
  const InductionResult p = Induce(s.world, GroundTruthFromScenario(s), perfect_session);
  const PlanCheck good = CheckPlan(p.plan, s.world);
  EXPECT_TRUE(good.ok) << good.reason;
  EXPECT_EQ(good.loop_iterations_beyond_demonstration, 0);
}

// the dropped-group check replays the demonstration without the dropped groups: paper_case's
// OG3 is not needed; OG2 is (it frees shelf 10 for OG4), so a plan that dropped it fails
TEST(PlanCheckTest, DroppedGroupsAreNotNeededButANeededOneIs) {
  const world::Scenario s =
      world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/paper_case.yaml");
  oracles::PerfectOracle oracle(s, {});
  dialog::Session session(oracle);
  InductionResult r = Induce(s.world, GroundTruthFromScenario(s), session);
  ASSERT_TRUE(r.ok) << r.reason;
  const PlanCheck check = CheckPlan(r.plan, s.world);
  EXPECT_TRUE(check.ok) << check.reason;
  EXPECT_TRUE(check.reached_without_dropped) << check.without_dropped_reason;
  EXPECT_EQ(check.executed_groups, (std::vector<int>{0, 1, 3}));
  r.plan.roles[1] = GroupRole::kSuperfluous;  // as if OG2 had been dropped
  const PlanCheck without = CheckPlan(r.plan, s.world);
  EXPECT_FALSE(without.reached_without_dropped);
  EXPECT_FALSE(without.ok);
  EXPECT_NE(without.without_dropped_reason.find("OG4: precondition"), std::string::npos)
      << without.without_dropped_reason;
  EXPECT_NE(without.without_dropped_reason.find("space(cylinder,(-70 180 530))"), std::string::npos)
      << without.without_dropped_reason;
}

}  // namespace
}  // namespace rpd::execution
