// The seed's example (section 4, Figures 10-13): paper_case with ground-truth BOs.

#include <gtest/gtest.h>

#include "framework/dialog/session.h"
#include "framework/induction/induce.h"
#include "framework/language/text_format.h"
#include "oracles/accept_all_oracle.h"
#include "oracles/perfect_oracle.h"
#include "oracles/scripted_oracle.h"

namespace rpd::induction {
namespace {

using language::Condition;

world::Scenario PaperCase() {
  return world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/paper_case.yaml");
}

// seed Figure 13 with its typo fixed (space(cub1,...) -> space(cube,...))
const char* kFigure13 =
    "(on(cyl1,tray) ^ type(cyl1,cylinder) ^ space(cylinder,(-68 240 530)) ^ on(cyl2,tray) ^ "
    "type(cyl2,cylinder) ^ space(cylinder,(-70 180 530))) v (on(cyl1,tray) ^ type(cyl1,cylinder) "
    "^ space(cylinder,(-68 240 530)) ^ on(cyl2,tray) ^ type(cyl2,cylinder) ^ in(cub1,shelf10) ^ "
    "type(cub1,cube) ^ position(cub1,(-72 170 530)) ^ space(cube,(225 205 460)))";

InductionResult RunInduction(dialog::Oracle& oracle, dialog::Transcript* transcript = nullptr) {
  const world::Scenario s = PaperCase();
  const BoSequence bos = GroundTruthFromScenario(s);
  dialog::Session session(oracle);
  InductionResult r = Induce(s.world, bos, session);
  if (transcript) *transcript = session.transcript();
  return r;
}

TEST(PaperCaseTest, PerfectOracleGivesFigures12And13) {
  const world::Scenario s = PaperCase();
  oracles::PerfectOracle oracle(s, {});
  const InductionResult r = RunInduction(oracle);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(FormatPlanOutline(r.plan), "OG1 ; if not space(cylinder,(-70 180 530)) then OG2 ; OG4");
  ASSERT_EQ(r.plan.roles.size(), 4u);
  EXPECT_EQ(r.plan.roles[0], GroupRole::kIntended);
  EXPECT_EQ(r.plan.roles[1], GroupRole::kConditioned);
  EXPECT_EQ(r.plan.roles[2], GroupRole::kSuperfluous);
  EXPECT_EQ(r.plan.roles[3], GroupRole::kIntended);
  EXPECT_EQ(r.plan.precondition.size(), 2u);
  EXPECT_EQ(r.plan.precondition, language::ParseCondition(kFigure13))
      << FormatPrecondition(r.plan);
  std::cout << "Figure 10: " << FormatDemonstrationPostcondition(r.plan) << "\n";
  std::cout << "Figure 12: " << FormatPlanOutline(r.plan) << "\n";
  std::cout << "Figure 13:\n" << FormatPrecondition(r.plan) << "\n";
  std::cout << language::FormatPlanFile(r.plan.plans);
}

}  // namespace
}  // namespace rpd::induction
