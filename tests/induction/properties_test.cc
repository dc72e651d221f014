// Properties of the induction on every scenario and many seeds: the induced precondition holds in
// the demonstration's initial world, walking the plan on the world model reaches the intention,
// and the dropped groups are never executed (so never needed). Seeds vary the demonstration (the
// BO positions jittered by up to 0.4 mm, as a demonstrator would) and the noisy oracle.

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/core/random.h"
#include "framework/dialog/session.h"
#include "framework/induction/induce.h"
#include "framework/induction/plan_check.h"
#include "framework/language/text_format.h"
#include "oracles/accept_all_oracle.h"
#include "oracles/noisy_oracle.h"
#include "oracles/perfect_oracle.h"

namespace rpd::induction {
namespace {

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

BoSequence Jitter(BoSequence bos, core::RandomGenerator& rng) {
  for (size_t i = 0; i < bos.size(); ++i) {
    bos[i].p_end_W.x() += core::Uniform(rng, -0.0004, 0.0004);
    bos[i].p_end_W.y() += core::Uniform(rng, -0.0004, 0.0004);
    if (i > 0) bos[i].p_start_W = bos[i - 1].p_end_W;
  }
  return bos;
}

void ExpectProperties(const world::Scenario& s, const BoSequence& bos, dialog::Oracle& oracle,
                      const std::string& label) {
  SCOPED_TRACE(label);
  dialog::Session session(oracle);
  const InductionResult r = Induce(s.world, bos, session);
  ASSERT_TRUE(r.ok) << r.reason;
  const PlanCheck check = CheckPlan(r.plan, s.world);
  EXPECT_TRUE(check.precondition_holds) << FormatPrecondition(r.plan);
  EXPECT_TRUE(check.intention_reached)
      << check.reason << "\nplan: " << FormatPlanOutline(r.plan)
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
  for (const auto& file : files) {
    const world::Scenario s = world::LoadScenario(file);
    const BoSequence truth = GroundTruthFromScenario(s);
    for (int i = 0; i < 12; ++i) {
      const std::uint64_t seed = base + static_cast<std::uint64_t>(i);
      auto rng = core::DeriveStream(seed, s.name(), "jitter");
      const BoSequence bos = i == 0 ? truth : Jitter(truth, rng);
      const std::string label = fmt::format("{} seed {}", s.name(), seed);
      oracles::PerfectOracle perfect(s, {});
      ExpectProperties(s, bos, perfect, label + " perfect");
      oracles::AcceptAllOracle accept_all;
      ExpectProperties(s, bos, accept_all, label + " accept_all");
      oracles::NoisyOracleOptions no;
      no.seed = seed;
      no.key = s.name();
      no.error_rate = 0.2;
      no.flip_variables = false;  // variables may change what a branch condition means
      oracles::NoisyOracle noisy(s, {}, no);
      ExpectProperties(s, bos, noisy, label + " noisy");
    }
  }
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
    const BoSequence bos = GroundTruthFromScenario(s);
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
    if (op.kind == language::Operator::Kind::kBasic && op.basic.kind == language::BoKind::kGrip) {
      grip_on_variable = op.basic.object && op.basic.object->is_variable();
    }
  }
  EXPECT_TRUE(grip_on_variable);
  EXPECT_EQ(r.plan.plans.plans.size(), 2u);  // the plan and the one generalized group
  EXPECT_TRUE(CheckPlan(r.plan, s.world).ok);
}

}  // namespace
}  // namespace rpd::induction
