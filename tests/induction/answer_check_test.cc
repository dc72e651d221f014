// The dialog's answer checks (framework/induction/answer_check.h): every check with a hand-made
// wrong answer through the scripted oracle, its re-ask (the answers file's `attempt: 2` entry),
// the re-ask bound, and the perfect oracle, which is never asked again.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/dialog/session.h"
#include "framework/induction/answer_check.h"
#include "framework/induction/induce.h"
#include "framework/language/text_format.h"
#include "oracles/matching.h"
#include "oracles/perfect_oracle.h"
#include "oracles/scripted_oracle.h"

namespace rpd::induction {
namespace {

using ::testing::HasSubstr;

world::Scenario Load(const std::string& name) {
  return world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/" + name + ".yaml");
}

const char* kFigure12 = "OG1 ; if not space(cylinder,(-70 180 530)) then OG2 ; OG4";

// the seed's Figure 11 answers (tests/data/induction/paper_case_answers.yaml), one flow entry per
// group
const std::vector<std::pair<std::string, std::string>> kIntention = {
    {"OG1",
     "select: [\"position(cyl1,(-68 240 530))\", \"in(cyl1,shelf9)\", \"type(cyl1,cylinder)\"]"},
    {"OG2", "select: []"},
    {"OG3", "select: []"},
    {"OG4",
     "select: [\"position(cyl2,(-70 180 530))\", \"in(cyl2,shelf10)\", \"type(cyl2,cylinder)\"]"},
};
const std::vector<std::pair<std::string, std::string>> kCriteria = {
    {"OG1",
     "keep: [\"on(cyl1,tray)\", \"type(cyl1,cylinder)\"], variables: [{constant: \"(220 225 "
     "460)\", name: p1}]"},
    {"OG2", "keep: [\"in(cub1,shelf10)\", \"type(cub1,cube)\", \"position(cub1,(-72 170 530))\"]"},
    {"OG4",
     "keep: [\"on(cyl2,tray)\", \"type(cyl2,cylinder)\"], variables: [{constant: \"(307 65 460)\", "
     "name: p2}]"},
};

// the answers file with `wrong` as the first answer to `group`'s question in `section`; the right
// one answers its re-asks unless `insist`
std::string Answers(const std::string& section, const std::string& group, const std::string& wrong,
                    bool insist = false) {
  std::string out;
  for (const auto& [name, entries] :
       std::vector<std::pair<std::string, const std::vector<std::pair<std::string, std::string>>*>>{
           {"intention", &kIntention}, {"criteria", &kCriteria}}) {
    out += name + ":\n";
    for (const auto& [g, right] : *entries) {
      if (name == section && g == group) {
        out += fmt::format("  - {{group: {}, {}}}\n", g, wrong);
        if (!insist) out += fmt::format("  - {{group: {}, attempt: 2, {}}}\n", g, right);
      } else {
        out += fmt::format("  - {{group: {}, {}}}\n", g, right);
      }
    }
  }
  return out;
}

struct Outcome {
  InductionResult result;
  dialog::Transcript transcript;
};

Outcome InducePaperCase(const std::string& answers, int max_reasks = 2) {
  const world::Scenario s = Load("paper_case");
  oracles::ScriptedOracle oracle(answers, "answers.yaml");
  dialog::Session session(oracle, dialog::SessionOptions{max_reasks});
  Outcome run;
  run.result = Induce(s.world, GroundTruthFromScenario(s), session);
  run.transcript = session.transcript();
  return run;
}

struct Case {
  const char* what;
  const char* section;
  const char* group;
  const char* wrong;
  const char* reason;
};

const Case kCases[] = {
    {"an intention that held before the demonstration", "intention", "OG3",
     "select: [\"on(cub2,tray)\", \"type(cub2,cube)\"]",
     "OG3 (cub2): the demonstration does not reach what was chosen (on(cub2,tray), "
     "type(cub2,cube)): it held before the demonstration began"},
    {"only the space the object left", "intention", "OG3",
     "select: [\"space(cube,(180 140 460))\"]",
     "OG3 (cub2): the demonstration does not reach what was chosen (space(cube,(180 140 460)))"},
    {"a position without the relation that holds there", "intention", "OG1",
     "select: [\"position(cyl1,(-68 240 530))\", \"type(cyl1,cylinder)\"]",
     "OG1 (cyl1): cyl1's position was chosen but not in(cyl1,shelf9), which holds wherever the "
     "demonstration put cyl1"},
    {"a relation without the object's type", "intention", "OG4", "select: [\"in(cyl2,shelf10)\"]",
     "OG4 (cyl2): in(cyl2,shelf10) was chosen but not type(cyl2,cylinder)"},
    {"a variable for a place the demonstration put an object at", "intention", "OG4",
     "select: [\"position(cyl2,(-70 180 530))\", \"in(cyl2,shelf10)\", \"type(cyl2,cylinder)\"], "
     "variables: [{constant: \"(-70 180 530)\", name: t}]",
     "OG4 (cyl2): (-70 180 530) is where the demonstration put an object, not where it gripped "
     "one"},
    {"a type made a variable", "intention", "OG1",
     "select: [\"position(cyl1,(-68 240 530))\", \"in(cyl1,shelf9)\", \"type(cyl1,cylinder)\"], "
     "variables: [{constant: cylinder, name: k}]",
     "OG1 (cyl1): cylinder is a type"},
    {"a grip measurement made a variable", "criteria", "OG1",
     "keep: [\"on(cyl1,tray)\", \"type(cyl1,cylinder)\"], variables: [{constant: \"(220 225 "
     "460)\", "
     "name: p1}, {constant: \"2692\", name: w}]",
     "OG1 (cyl1): 2692 is a measurement of a demonstrated grip"},
    {"a grip frame kept with a variable position", "criteria", "OG1",
     "keep: [\"on(cyl1,tray)\", \"type(cyl1,cylinder)\", \"grip_frame(cyl1,(220,225,480))\", "
     "\"position(cyl1,(220 225 460))\"], variables: [{constant: \"(220 225 460)\", name: p1}]",
     "OG1 (cyl1): grip_frame(cyl1,(220,225,480)) fixes where cyl1 is gripped, but its position "
     "(220 225 460) is the variable ?p1"},
    {"a grip frame kept without the position", "criteria", "OG2",
     "keep: [\"in(cub1,shelf10)\", \"type(cub1,cube)\", \"grip_frame(cub1,(-72,170,540))\"]",
     "OG2 (cub1): grip_frame(cub1,(-72,170,540)) fixes where cub1 is gripped, but "
     "position(cub1,(-72 170 530)) was dropped"},
    {"an object variable the criterion says nothing about", "criteria", "OG2",
     "keep: [], variables: [{constant: cub1, name: b}]",
     "OG2 (cub1): ?b stands for the object gripped, but the criterion keeps nothing about it"},
};

TEST(AnswerCheckTest, EveryCheckReasksWithItsReasonAndTheRightAnswerGivesFigure12) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.what);
    const Outcome run = InducePaperCase(Answers(c.section, c.group, c.wrong));
    ASSERT_TRUE(run.result.ok) << run.result.reason;
    EXPECT_EQ(FormatPlanOutline(run.result.plan), kFigure12);
    // the wrong answer is in the transcript with its reason, then the re-ask
    const auto& entries = run.transcript.entries;
    const auto rejected = std::find_if(entries.begin(), entries.end(),
                                       [](const dialog::TranscriptEntry& e) { return e.rejected; });
    ASSERT_NE(rejected, entries.end());
    EXPECT_THAT(*rejected->rejected, HasSubstr(c.reason));
    ASSERT_NE(rejected + 1, entries.end());
    EXPECT_EQ((rejected + 1)->subject, rejected->subject);
    EXPECT_FALSE((rejected + 1)->rejected.has_value());
    EXPECT_EQ(run.transcript.cost.reasks, 1);
    EXPECT_EQ(run.transcript.cost.questions, 11);  // 7, the re-ask and 3 place questions
    const std::string kind = std::string(c.section) == "criteria" ? "criterion" : "intention";
    EXPECT_EQ(run.transcript.ReasksOf(kind), 1);
  }
}

TEST(AnswerCheckTest, TheInductionRefusesAfterTheLastReask) {
  const Case& c = kCases[0];
  for (int max_reasks : {0, 2}) {
    SCOPED_TRACE(max_reasks);
    const Outcome run = InducePaperCase(Answers(c.section, c.group, c.wrong, true), max_reasks);
    EXPECT_FALSE(run.result.ok);
    EXPECT_THAT(run.result.reason,
                HasSubstr(fmt::format("the dialog refused: intention OG3 (cub2): no answer passed "
                                      "its check in {} asks (at most {} re-asks); the last: OG3 "
                                      "(cub2): the demonstration does not reach",
                                      max_reasks + 1, max_reasks)));
    EXPECT_EQ(run.transcript.cost.reasks, max_reasks);
    EXPECT_TRUE(run.transcript.refused.has_value());
    // nothing after the refused question was asked
    EXPECT_EQ(run.transcript.entries.back().subject, "OG3 (cub2)");
  }
}

// the scripted oracle's own checks stop contradictory names first; the induction's check of the
// earlier answers, on the checker directly
TEST(AnswerCheckTest, VariablesMustAgreeWithTheEarlierAnswers) {
  const world::Scenario s = Load("paper_case");
  const trace::BoSequence bos = GroundTruthFromScenario(s);
  const GroupingResult grouping = FormObjectGroups(bos.bos);
  ASSERT_TRUE(grouping.ok);
  const ForwardTrace forward = TraceForward(s.world, bos.bos, grouping.groups);
  ASSERT_TRUE(forward.ok);
  const AnswerChecker checker(s.world, bos.bos, forward, {});
  dialog::CriterionQuestion q;
  q.group = 0;
  q.group_name = "OG1";
  q.object = "cyl1";
  q.literals = forward.groups[0].criterion;
  const language::Term start = oracles::ParseTerm("(220 225 460)", "term");
  const language::Term cyl1 = language::Term::Symbol("cyl1");
  q.constants = {cyl1, start};
  dialog::CriterionAnswer a;
  a.keep = {2, 3};  // on(cyl1,tray), type(cyl1,cylinder)
  a.variables = {{1, "p1"}};
  EXPECT_EQ(checker.Criterion(q, a, {}), "");
  EXPECT_EQ(checker.Criterion(q, a, {{start, "p1"}}), "");
  EXPECT_THAT(checker.Criterion(q, a, {{start, "p9"}}),
              HasSubstr("OG1 (cyl1): (220 225 460) is already the variable ?p9 (an earlier "
                        "answer), here ?p1: one constant, one variable"));
  EXPECT_THAT(checker.Criterion(q, a, {{cyl1, "p1"}}),
              HasSubstr("?p1 already stands for cyl1, here also for (220 225 460): one variable, "
                        "one constant"));
  // the kept criterion, generalized, holds for cyl1 where it was gripped
  a.variables = {{0, "c"}, {1, "p1"}};
  a.keep = {2, 3, 4};
  EXPECT_EQ(checker.Criterion(q, a, {}), "");
  // a question that generalizes a place on purpose registers it
  dialog::IntentionQuestion iq;
  iq.group = 0;
  iq.group_name = "OG1";
  iq.object = "cyl1";
  iq.atoms = {oracles::ParseLiteral("in(cyl1,shelf9)", "atom"),
              oracles::ParseLiteral("type(cyl1,cylinder)", "atom")};
  const language::Term target = oracles::ParseTerm("(-68 240 530)", "term");
  iq.constants = {target};
  dialog::IntentionAnswer ia;
  ia.selected = {0, 1};
  ia.variables = {{0, "t"}};
  EXPECT_THAT(checker.Intention(iq, ia, {}), HasSubstr("where the demonstration put an object"));
  AnswerChecker allowing(s.world, bos.bos, forward, {});
  allowing.AllowVariable(target);
  EXPECT_EQ(allowing.Intention(iq, ia, {}), "");
}

// a loop answer is checked against the demonstrated iterations: sorting's first loop (OG1-OG2,
// the cubes into bin_a) answered by the scripted oracle, everything else by the perfect one
struct PerfectButLoops : dialog::Oracle {
  oracles::PerfectOracle perfect;
  oracles::ScriptedOracle loops;
  PerfectButLoops(const world::Scenario& s, const std::string& answers)
      : perfect(s, {}), loops(answers, "answers.yaml") {}
  std::string name() const override { return "perfect_but_loops"; }
  dialog::SegmentationAnswer Answer(const dialog::SegmentationQuestion& q) override {
    return perfect.Answer(q);
  }
  dialog::IntentionAnswer Answer(const dialog::IntentionQuestion& q) override {
    return perfect.Answer(q);
  }
  dialog::CriterionAnswer Answer(const dialog::CriterionQuestion& q) override {
    return perfect.Answer(q);
  }
  dialog::LoopAnswer Answer(const dialog::LoopQuestion& q) override {
    return q.group_names.front() == "OG1" ? loops.Answer(q) : perfect.Answer(q);
  }
};

TEST(AnswerCheckTest, ALoopConditionMustCoverTheDemonstratedIterations) {
  const world::Scenario s = Load("sorting");
  const char* right =
      "  - {groups: [OG1, OG2], attempt: 2, accept: true, kind: while, condition: \"on(?c,tray) ^ "
      "type(?c,cube)\"}\n";
  const struct {
    const char* wrong;
    const char* reason;
  } cases[] = {
      {"kind: while, condition: \"in(?c,bin_a)\"",
       "OG1-OG2: while in(?c,bin_a) does not cover the demonstrated iterations: it does not hold "
       "before iteration 1 (OG1)"},
      {"kind: repeat, condition: \"in(?c,bin_a)\"",
       "OG1-OG2: repeat until in(?c,bin_a) does not cover the demonstrated iterations: it holds "
       "after iteration 1 (OG1), so the loop would stop there"},
  };
  std::string perfect_plan;
  {
    oracles::PerfectOracle perfect(s, {});
    dialog::Session session(perfect);
    const InductionResult r = Induce(s.world, GroundTruthFromScenario(s), session);
    ASSERT_TRUE(r.ok) << r.reason;
    perfect_plan = language::FormatPlanFile(r.plan.plans);
    EXPECT_EQ(session.transcript().cost.reasks, 0);
  }
  for (const auto& c : cases) {
    SCOPED_TRACE(c.wrong);
    PerfectButLoops oracle(
        s, fmt::format("loops:\n  - {{groups: [OG1, OG2], accept: true, {}}}\n{}", c.wrong, right));
    dialog::Session session(oracle);
    const InductionResult r = Induce(s.world, GroundTruthFromScenario(s), session);
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_EQ(language::FormatPlanFile(r.plan.plans), perfect_plan);
    const dialog::Transcript& t = session.transcript();
    EXPECT_EQ(t.ReasksOf("loop"), 1);
    const auto rejected = std::find_if(t.entries.begin(), t.entries.end(),
                                       [](const dialog::TranscriptEntry& e) { return e.rejected; });
    ASSERT_NE(rejected, t.entries.end());
    EXPECT_EQ(rejected->kind, "loop");
    EXPECT_EQ(*rejected->rejected, c.reason);
  }
  // a condition that is not in the planning language is asked again too (the session's
  // validation only requires a non-empty one)
  dialog::LoopQuestion q;
  q.groups = {0, 1};
  q.group_names = {"OG1", "OG2"};
  const GroupingResult grouping = FormObjectGroups(GroundTruthFromScenario(s).bos);
  const trace::BoSequence bos = GroundTruthFromScenario(s);
  const ForwardTrace forward = TraceForward(s.world, bos.bos, grouping.groups);
  ASSERT_TRUE(forward.ok);
  const AnswerChecker checker(s.world, bos.bos, forward, {});
  EXPECT_THAT(checker.Loop(q, {true, "while", "on(?c,"}),
              HasSubstr("OG1-OG2: the condition 'on(?c,' is not in the planning language"));
  EXPECT_EQ(checker.Loop(q, {false, "repeat", ""}), "");  // a rejected loop needs no check
}

TEST(AnswerCheckTest, AWhileLoopMustNotTakeTheObjectOfANeedlessGroup) {
  // clear_table: three cubes from the table into the bin; an intention answer that made the first
  // group (cub1) needless leaves cub1 on the table in the plan, so a loop over the other two
  // groups "while a cube is on the table" would move it too
  const world::Scenario s = Load("clear_table");
  const trace::BoSequence bos = GroundTruthFromScenario(s);
  const GroupingResult grouping = FormObjectGroups(bos.bos);
  const ForwardTrace forward = TraceForward(s.world, bos.bos, grouping.groups);
  ASSERT_TRUE(forward.ok);
  const AnswerChecker checker(s.world, bos.bos, forward, {});
  dialog::LoopQuestion q;
  q.groups = {1, 2};
  q.group_names = {"OG2", "OG3"};
  const dialog::LoopAnswer a{true, "while", "on(?c,table) ^ type(?c,cube)"};
  EXPECT_EQ(checker.Loop(q, a), "");  // nothing dropped: it covers OG2 and OG3
  EXPECT_EQ(checker.Loop(q, a, {0}),
            "OG2-OG3: while on(?c,table) ^ type(?c,cube) also holds for cub1, whose manipulation "
            "an earlier answer made needless: the plan leaves cub1 where it stands and the loop "
            "would move it");
  // a condition the needless object does not meet where it stands passes
  EXPECT_EQ(
      checker.Loop(
          q, {true, "while", "on(?c,table) ^ type(?c,cube) ^ not position(?c,(190 80 460))"}, {0}),
      "");
}

// the perfect oracle's answers pass every check in every suite scenario, and checking them
// changes nothing in the plan
TEST(AnswerCheckTest, ThePerfectOracleIsNeverAskedAgain) {
  for (const char* name : {"paper_case", "sorting", "stacking", "pallet"}) {
    SCOPED_TRACE(name);
    const world::Scenario s = Load(name);
    std::string plans[2];
    for (bool check : {true, false}) {
      oracles::PerfectOracle perfect(s, {});
      dialog::Session session(perfect, dialog::SessionOptions{0});
      InductionOptions options;
      options.check_answers = check;
      const InductionResult r = Induce(s.world, GroundTruthFromScenario(s), session, options);
      ASSERT_TRUE(r.ok) << r.reason;
      EXPECT_EQ(session.transcript().cost.reasks, 0);
      for (const auto& e : session.transcript().entries) EXPECT_FALSE(e.rejected) << e.subject;
      plans[check] = language::FormatPlanFile(r.plan.plans);
    }
    EXPECT_EQ(plans[0], plans[1]);
  }
}

// --- place meanings: next_to (tests/data/execution/next_to.yaml: b2 released 35 mm beside b1)
// -----

std::string NextToText() {
  return core::ReadFile(std::string(RPD_SOURCE_DIR) + "/tests/data/execution/next_to.yaml");
}

// the scenario with b2 released at `b2` (a "(x y z)" position in mm, also the goal's)
world::Scenario NextToWith(const std::string& to_position, const std::string& goal) {
  std::string text = NextToText();
  const auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  };
  replace("to_position: [0.215, 0.19, 0.46]", "to_position: " + to_position);
  replace("position(b2,(215 190 460))", goal);
  return world::LoadScenarioString(text, "next_to_variant.yaml");
}

// the perfect oracle, but the place question about `group` is answered `first`, and its re-asks
// `then`; the re-asks' reasons and the offered meanings are kept
class PlaceAnswerer final : public dialog::Oracle {
 public:
  PlaceAnswerer(const world::Scenario& s, std::string group, std::string first, std::string then)
      : perfect_(s, {}),
        group_(std::move(group)),
        first_(std::move(first)),
        then_(std::move(then)) {}
  std::string name() const override { return "place_answerer"; }
  dialog::SegmentationAnswer Answer(const dialog::SegmentationQuestion& q) override {
    return perfect_.Answer(q);
  }
  dialog::IntentionAnswer Answer(const dialog::IntentionQuestion& q) override {
    return perfect_.Answer(q);
  }
  dialog::CriterionAnswer Answer(const dialog::CriterionQuestion& q) override {
    return perfect_.Answer(q);
  }
  dialog::LoopAnswer Answer(const dialog::LoopQuestion& q) override { return perfect_.Answer(q); }
  dialog::PlaceAnswer Answer(const dialog::PlaceQuestion& q) override {
    std::vector<std::string> kinds;
    for (const auto& m : q.options) kinds.push_back(dialog::FormatPlaceMeaning(m));
    offered[q.group_name] = kinds;
    if (q.group_name != group_) return perfect_.Answer(q);
    reasons.push_back(q.reask.reason);
    const std::string& kind = q.reask.attempt == 0 ? first_ : then_;
    for (size_t i = 0; i < q.options.size(); ++i) {
      if (q.options[i].kind == kind) return dialog::PlaceAnswer{static_cast<int>(i)};
    }
    ADD_FAILURE() << kind << " is not offered to " << q.group_name;
    return {};
  }
  std::vector<std::string> reasons;
  std::map<std::string, std::vector<std::string>> offered;

 private:
  oracles::PerfectOracle perfect_;
  std::string group_, first_, then_;
};

TEST(AnswerCheckTest, NextToIsOfferedOnTheSameSupportAndAcceptedBesideThePreviousObject) {
  const world::Scenario s = world::LoadScenarioString(NextToText(), "next_to.yaml");
  PlaceAnswerer oracle(s, "OG2", "next_to", "next_to");
  dialog::Session session(oracle);
  const InductionResult r = Induce(s.world, GroundTruthFromScenario(s), session);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(session.transcript().ReasksOf("place"), 0);
  // OG1 has no object placed before it; OG2 rests on the tray like b1
  EXPECT_EQ(oracle.offered["OG1"], (std::vector<std::string>{"point", "free on tray"}));
  EXPECT_EQ(oracle.offered["OG2"],
            (std::vector<std::string>{"point", "free on tray", "next_to previous"}));
  ASSERT_EQ(r.plan.places.size(), 2u);
  EXPECT_EQ(r.plan.places[1].meaning.kind, "next_to");
  EXPECT_NEAR(r.plan.places[1].offset.x(), 0.035, 1e-3);
  EXPECT_NEAR(r.plan.places[1].offset.y(), 0.0, 1e-3);
}

TEST(AnswerCheckTest, NextToAReleaseFarFromThePreviousObjectIsReasked) {
  // b2 released at (300 270 460), 106 mm from b1's footprint (at (180 190 460))
  const world::Scenario s = NextToWith("[0.30, 0.27, 0.46]", "position(b2,(300 270 460))");
  const char* reason =
      "OG2 (b2): next_to previous contradicts the demonstration, which released b2 106 mm from "
      "b1, the object placed before it (next to: within 50 mm of it)";
  {
    PlaceAnswerer oracle(s, "OG2", "next_to", "free");
    dialog::Session session(oracle);
    const InductionResult r = Induce(s.world, GroundTruthFromScenario(s), session);
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_EQ(session.transcript().ReasksOf("place"), 1);
    ASSERT_EQ(oracle.reasons.size(), 2u);
    EXPECT_EQ(oracle.reasons[0], "");
    EXPECT_EQ(oracle.reasons[1], reason);
    EXPECT_EQ(r.plan.places[1].meaning.kind, "free");
  }
  {  // a user who insists: the induction refuses after the last re-ask
    PlaceAnswerer oracle(s, "OG2", "next_to", "next_to");
    dialog::Session session(oracle, dialog::SessionOptions{2});
    const InductionResult r = Induce(s.world, GroundTruthFromScenario(s), session);
    EXPECT_FALSE(r.ok);
    EXPECT_THAT(r.reason, HasSubstr("the dialog refused"));
    EXPECT_THAT(r.reason, HasSubstr(reason));
    EXPECT_EQ(session.transcript().ReasksOf("place"), 2);
  }
}

TEST(AnswerCheckTest, PlaceMeaningsMustAgreeWithWhatThePartWasReleasedOnto) {
  // a shelf beside the tray: b1 at the tray's edge, b2 12.5 mm from it but on the shelf
  std::string text = NextToText();
  const std::string tray =
      "    - {name: tray, type: tray, role: support, box: [0.24, 0.30, 0.01], position: [0.22, "
      "0.16, 0.45]}\n";
  const size_t at = text.find(tray);
  ASSERT_NE(at, std::string::npos);
  text.insert(at + tray.size(),
              "    - {name: shelf, type: shelf, role: support, box: [0.06, 0.30, 0.01], position: "
              "[0.37, 0.16, 0.45]}\n");
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"to_position: [0.18, 0.19, 0.46]", "to_position: [0.32, 0.19, 0.46]"},
           {"to_position: [0.215, 0.19, 0.46]", "to_position: [0.36, 0.19, 0.46]"},
           {"position(b1,(180 190 460))", "position(b1,(320 190 460))"},
           {"position(b2,(215 190 460))", "position(b2,(360 190 460))"},
           {"on(b2,tray)", "on(b2,shelf)"}}) {
    const size_t i = text.find(from);
    ASSERT_NE(i, std::string::npos) << from;
    text.replace(i, from.size(), to);
  }
  const world::Scenario s = world::LoadScenarioString(text, "shelf.yaml");
  const trace::BoSequence bos = GroundTruthFromScenario(s);
  const GroupingResult grouping = FormObjectGroups(bos.bos);
  ASSERT_TRUE(grouping.ok);
  const ForwardTrace forward = TraceForward(s.world, bos.bos, grouping.groups);
  ASSERT_TRUE(forward.ok) << forward.reason;
  ASSERT_EQ(forward.groups[1].support_end, "shelf");
  const AnswerChecker checker(s.world, bos.bos, forward, {});
  dialog::PlaceQuestion q;
  q.group = 1;
  q.group_name = "OG2";
  q.object = "b2";
  q.support = "shelf";
  q.previous = "b1";
  q.options = {{"point", ""},
               {"free", "shelf"},
               {"free", "tray"},
               {"on_top", "previous"},
               {"next_to", "previous"}};
  EXPECT_EQ(checker.Place(q, {0}), "");
  EXPECT_EQ(checker.Place(q, {1}), "");
  EXPECT_EQ(
      checker.Place(q, {2}),
      "OG2 (b2): free on tray contradicts the demonstration, which released b2 on / in shelf");
  EXPECT_EQ(checker.Place(q, {3}),
            "OG2 (b2): on_top of previous contradicts the demonstration, which released b2 on / "
            "in shelf, not on b1");
  EXPECT_EQ(checker.Place(q, {4}),
            "OG2 (b2): next_to previous contradicts the demonstration, which released b2 on / in "
            "shelf while b1, the object placed before it, rests on / in tray (next to: on the "
            "same support)");
  q.previous.clear();
  EXPECT_EQ(checker.Place(q, {4}), "OG2 (b2): next_to previous: no object was placed before b2");
  // the induction itself offers next_to on the same support only
  PlaceAnswerer oracle(s, "none", "", "");
  dialog::Session session(oracle);
  ASSERT_TRUE(Induce(s.world, bos, session).ok);
  EXPECT_EQ(oracle.offered["OG2"], (std::vector<std::string>{"point", "free on shelf"}));
}

}  // namespace
}  // namespace rpd::induction
