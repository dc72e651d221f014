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

// FormatPrecondition's text of Figure 13: the seed's literal order in both disjuncts
const char* kFigure13Text =
    "(on(cyl1,tray) ^ type(cyl1,cylinder) ^ space(cylinder,(-68 240 530)) ^ on(cyl2,tray) ^ "
    "type(cyl2,cylinder) ^ space(cylinder,(-70 180 530)))\n"
    "v (on(cyl1,tray) ^ type(cyl1,cylinder) ^ space(cylinder,(-68 240 530)) ^ on(cyl2,tray) ^ "
    "type(cyl2,cylinder) ^ in(cub1,shelf10) ^ type(cub1,cube) ^ position(cub1,(-72 170 530)) ^ "
    "space(cube,(225 205 460)))";

// seed Figure 10, the demonstration's postcondition, with its typos fixed (in(cyl2,shelf10),
// type(cyl2,...)) and one documented difference (framework/induction/README.md, "Space
// overlap"): the place cub1 left in shelf 10 is taken by cyl2, so its space(cube, ...) does not
// last (the seed lists it, at a misprinted place)
const char* kFigure10 =
    "position(cyl1,(-68 240 530)) ^ in(cyl1,shelf9) ^ type(cyl1,cylinder) ^ "
    "space(cylinder,(220 225 460)) ^ position(cub1,(225 205 460)) ^ on(cub1,tray) ^ "
    "type(cub1,cube) ^ position(cub2,(125 245 460)) ^ on(cub2,tray) ^ type(cub2,cube) ^ "
    "space(cube,(180 140 460)) ^ position(cyl2,(-70 180 530)) ^ in(cyl2,shelf10) ^ "
    "type(cyl2,cylinder) ^ space(cylinder,(307 65 460))";

InductionResult RunInduction(dialog::Oracle& oracle, dialog::Transcript* transcript = nullptr) {
  const world::Scenario s = PaperCase();
  const trace::BoSequence bos = GroundTruthFromScenario(s);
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
  EXPECT_EQ(r.plan.precondition, language::ParseCondition(kFigure13)) << FormatPrecondition(r.plan);
  // the exact text and literal order of Figure 13 (cylinder start positions are variables)
  EXPECT_EQ(FormatPrecondition(r.plan), kFigure13Text);
  std::cout << "Figure 10: " << FormatDemonstrationPostcondition(r.plan) << "\n";
  std::cout << "Figure 12: " << FormatPlanOutline(r.plan) << "\n";
  std::cout << "Figure 13:\n" << FormatPrecondition(r.plan) << "\n";
  std::cout << language::FormatPlanFile(r.plan.plans);
}

// Figure 10 and the pre/postcondition of every object group, from the forward trace (before any
// generalization): each group needs its object's relations at the start and a place for it at
// the target; it deletes them and adds the object's relations at the target and the freed space
TEST(PaperCaseTest, Figure10AndTheGroupConditions) {
  const world::Scenario s = PaperCase();
  oracles::PerfectOracle oracle(s, {});
  const InductionResult r = RunInduction(oracle);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(FormatDemonstrationPostcondition(r.plan), kFigure10);
  struct Expected {
    const char* pre;
    const char* post;
  };
  const Expected expected[] = {
      {"on(cyl1,tray) ^ type(cyl1,cylinder) ^ position(cyl1,(220 225 460)) ^ "
       "space(cylinder,(-68 240 530))",
       "position(cyl1,(-68 240 530)) ^ in(cyl1,shelf9) ^ type(cyl1,cylinder) ^ "
       "space(cylinder,(220 225 460)) ^ not on(cyl1,tray) ^ not position(cyl1,(220 225 460)) ^ "
       "not space(cylinder,(-68 240 530))"},
      {"in(cub1,shelf10) ^ type(cub1,cube) ^ position(cub1,(-72 170 530)) ^ "
       "space(cube,(225 205 460))",
       "position(cub1,(225 205 460)) ^ on(cub1,tray) ^ type(cub1,cube) ^ "
       "space(cube,(-72 170 530)) ^ not in(cub1,shelf10) ^ not position(cub1,(-72 170 530)) ^ "
       "not space(cube,(225 205 460))"},
      {"on(cub2,tray) ^ type(cub2,cube) ^ position(cub2,(180 140 460)) ^ "
       "space(cube,(125 245 460))",
       "position(cub2,(125 245 460)) ^ on(cub2,tray) ^ type(cub2,cube) ^ "
       "space(cube,(180 140 460)) ^ not position(cub2,(180 140 460)) ^ "
       "not space(cube,(125 245 460))"},
      {"on(cyl2,tray) ^ type(cyl2,cylinder) ^ position(cyl2,(307 65 460)) ^ "
       "space(cylinder,(-70 180 530))",
       "position(cyl2,(-70 180 530)) ^ in(cyl2,shelf10) ^ type(cyl2,cylinder) ^ "
       "space(cylinder,(307 65 460)) ^ not on(cyl2,tray) ^ not position(cyl2,(307 65 460)) ^ "
       "not space(cylinder,(-70 180 530))"},
  };
  ASSERT_EQ(r.plan.forward.groups.size(), 4u);
  for (size_t k = 0; k < 4; ++k) {
    SCOPED_TRACE(r.plan.forward.groups[k].name);
    const Effects& e = r.plan.forward.groups[k].effects;
    EXPECT_EQ(language::FormatConjunction(e.pre), expected[k].pre);
    EXPECT_EQ(language::FormatConjunction(e.Post()), expected[k].post);
  }
}

TEST(PaperCaseTest, ScriptedFigure11AnswersGiveTheSamePlan) {
  const world::Scenario s = PaperCase();
  oracles::ScriptedOracle oracle(oracles::ScriptedOracleOptions{
      std::string(RPD_SOURCE_DIR) + "/tests/data/induction/paper_case_answers.yaml"});
  dialog::Transcript transcript;
  const InductionResult r = RunInduction(oracle, &transcript);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(FormatPlanOutline(r.plan), "OG1 ; if not space(cylinder,(-70 180 530)) then OG2 ; OG4");
  EXPECT_EQ(r.plan.precondition, language::ParseCondition(kFigure13));
  // Figure 11
  EXPECT_EQ(Condition::FromConjunction(r.plan.intention),
            language::ParseCondition("position(cyl1,(-68 240 530)) ^ in(cyl1,shelf9) ^ "
                                     "type(cyl1,cylinder) ^ position(cyl2,(-70 180 530)) ^ "
                                     "in(cyl2,shelf10) ^ type(cyl2,cylinder)"));
  // 4 intention questions + 3 criteria (OG3 is dropped before the criteria are asked) + 3 places
  EXPECT_EQ(transcript.cost.questions, 10);
  EXPECT_EQ(transcript.oracle, "scripted");
  // the cylinders' start positions are variables in the group plans' postconditions
  EXPECT_EQ(r.plan.variables.at("(220 225 460)"), "p1");
}

TEST(PaperCaseTest, PerfectAndScriptedTranscriptsAgreeOnCost) {
  const world::Scenario s = PaperCase();
  oracles::PerfectOracle perfect(s, {});
  dialog::Transcript a;
  RunInduction(perfect, &a);
  oracles::ScriptedOracle scripted(oracles::ScriptedOracleOptions{
      std::string(RPD_SOURCE_DIR) + "/tests/data/induction/paper_case_answers.yaml"});
  dialog::Transcript b;
  RunInduction(scripted, &b);
  EXPECT_EQ(a.cost.questions, b.cost.questions);
  EXPECT_EQ(a.cost.items_answered, b.cost.items_answered);
  EXPECT_EQ(a.cost.corrections, b.cost.corrections);
  // the transcript round-trips through YAML
  const dialog::Transcript back =
      core::LoadYamlString<dialog::Transcript>(dialog::FormatTranscript(a), "transcript.yaml");
  EXPECT_EQ(back.cost, a.cost);
  ASSERT_EQ(back.entries.size(), a.entries.size());
  EXPECT_EQ(back.entries[0].offered, a.entries[0].offered);
}

// accept_all intends every lasting change: every group with one is kept, nothing branches, and the
// precondition is the single conjunction of the demonstration's requirements (no generalization:
// start positions stay constants, the grip keeps its width and frame).
TEST(PaperCaseTest, AcceptAllKeepsEveryGroupWithoutBranches) {
  oracles::AcceptAllOracle oracle;
  dialog::Transcript transcript;
  const InductionResult r = RunInduction(oracle, &transcript);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(FormatPlanOutline(r.plan), "OG1 ; OG2 ; OG3 ; OG4");
  EXPECT_EQ(r.plan.precondition.size(), 1u);
  EXPECT_EQ(r.plan.precondition,
            language::ParseCondition(
                "on(cyl1,tray) ^ type(cyl1,cylinder) ^ position(cyl1,(220 225 460)) ^ "
                "space(cylinder,(-68 240 530)) ^ in(cub1,shelf10) ^ type(cub1,cube) ^ "
                "position(cub1,(-72 170 530)) ^ space(cube,(225 205 460)) ^ on(cub2,tray) ^ "
                "type(cub2,cube) ^ position(cub2,(180 140 460)) ^ space(cube,(125 245 460)) ^ "
                "on(cyl2,tray) ^ type(cyl2,cylinder) ^ position(cyl2,(307 65 460))"))
      << FormatPrecondition(r.plan);
  EXPECT_EQ(transcript.cost.corrections, 0);
  EXPECT_EQ(transcript.cost.questions, 12);  // 4 intention, 4 criteria, 4 places
  const language::Operator* og1 = r.plan.plans.Find("OG1");
  ASSERT_NE(og1, nullptr);
  EXPECT_EQ(language::FormatStep(og1->body[2]).find("grip(cyl1 | on(cyl1,tray)"),
            language::FormatStep(og1->body[2]).find("grip("));
  EXPECT_NE(language::FormatStep(og1->body[2]).find("(2692)"), std::string::npos);
}

TEST(PaperCaseTest, PlanFileRoundTripsThroughTheTextFormat) {
  const world::Scenario s = PaperCase();
  oracles::PerfectOracle oracle(s, {});
  const InductionResult r = RunInduction(oracle);
  const std::string text = language::FormatPlanFile(r.plan.plans);
  const language::PlanFile back = language::ParsePlanFile(text, "plan.txt");
  EXPECT_EQ(language::FormatPlanFile(back), text);
  EXPECT_TRUE(language::Validate(back).empty());
}

TEST(PaperCaseTest, GroupsAndForwardTraceFollowTheScript) {
  const world::Scenario s = PaperCase();
  const std::vector<trace::DemoBo> bos = GroundTruthFromScenario(s).bos;
  ASSERT_EQ(bos.size(), 32u);
  const GroupingResult g = FormObjectGroups(bos);
  ASSERT_TRUE(g.ok) << g.reason;
  ASSERT_EQ(g.groups.size(), 4u);
  EXPECT_EQ(g.groups[1].first_bo, 8);
  EXPECT_EQ(g.groups[1].grip_bo, 10);
  EXPECT_EQ(g.groups[1].last_bo, 15);
  const ForwardTrace ft = TraceForward(s.world, bos, g.groups);
  ASSERT_TRUE(ft.ok) << ft.reason;
  EXPECT_EQ(ft.groups[0].object, "cyl1");
  EXPECT_EQ(ft.groups[1].object, "cub1");
  EXPECT_EQ(ft.groups[2].object, "cub2");
  EXPECT_EQ(ft.groups[3].object, "cyl2");
  EXPECT_EQ(ft.groups[3].support_end, "shelf10");
  // OG1's postcondition as the seed prints it (Figure 10, first four atoms)
  EXPECT_EQ(language::FormatConjunction(ft.groups[0].effects.add),
            "position(cyl1,(-68 240 530)) ^ in(cyl1,shelf9) ^ type(cyl1,cylinder) ^ "
            "space(cylinder,(220 225 460))");
  // the grip's tightest criterion: width, tool frame, then every relation of the object then
  EXPECT_EQ(language::FormatConjunction(ft.groups[0].criterion),
            "grip_counts(cyl1,2692) ^ grip_frame(cyl1,(220,225,480)) ^ on(cyl1,tray) ^ "
            "type(cyl1,cylinder) ^ position(cyl1,(220 225 460))");
}

TEST(PaperCaseTest, BadSequencesAreExpectedOutcomes) {
  const world::Scenario s = PaperCase();
  trace::BoSequence bos = GroundTruthFromScenario(s);
  bos.bos.erase(bos.bos.begin() + 1);  // the approach before the first grip
  const GroupingResult g = FormObjectGroups(bos.bos);
  EXPECT_FALSE(g.ok);
  EXPECT_NE(g.reason.find("BO 2 (grip((220,225,480),(2692))): grip without an approach"),
            std::string::npos)
      << g.reason;
  oracles::AcceptAllOracle oracle;
  dialog::Session session(oracle);
  const InductionResult r = Induce(s.world, bos, session);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("not segmentable"), std::string::npos);
}

// segmented input: the review is the first question; the perfect oracle corrects the
// segmentation toward the ground truth and the induction goes on with the corrected sequence
TEST(PaperCaseTest, SegmentationReviewCorrectsAMislabelledBo) {
  const world::Scenario s = PaperCase();
  trace::BoSequence bos = GroundTruthFromScenario(s);
  std::vector<dialog::ReviewItem> truth;
  for (size_t i = 0; i < bos.bos.size(); ++i) {
    bos.bos[i].first_sample = static_cast<int>(10 * i);
    bos.bos[i].last_sample = static_cast<int>(10 * i + 9);
    truth.push_back({bos.bos[i].kind, bos.bos[i].first_sample, bos.bos[i].last_sample});
  }
  trace::BoSequence wrong = bos;
  wrong.bos[10].kind = trace::BoKind::kApproach;  // OG2's grip seen as an approach
  InductionOptions options;
  options.review_segmentation = true;
  {
    oracles::PerfectOracle oracle(s, truth);
    dialog::Session session(oracle);
    const InductionResult r = Induce(s.world, wrong, session, options);
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_EQ(FormatPlanOutline(r.plan),
              "OG1 ; if not space(cylinder,(-70 180 530)) then OG2 ; OG4");
    ASSERT_FALSE(session.transcript().entries.empty());
    EXPECT_EQ(session.transcript().entries[0].kind, "segmentation");
    EXPECT_EQ(session.transcript().entries[0].corrections, 1);
  }
  {
    oracles::AcceptAllOracle oracle;  // accepts the wrong segmentation
    dialog::Session session(oracle);
    const InductionResult r = Induce(s.world, wrong, session, options);
    EXPECT_FALSE(r.ok);
    // the grip seen as an approach: approach, approach, depart is a hover without a grip, so
    // OG2's ungrip finds the gripper free
    EXPECT_NE(r.reason.find("BO 15 (ungrip((225,205,470),(4939))): ungrip with a free gripper"),
              std::string::npos)
        << r.reason;
  }
}

}  // namespace
}  // namespace rpd::induction
