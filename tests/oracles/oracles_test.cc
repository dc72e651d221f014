// The oracles: scripted (strict answers files), noisy (seeded), registry; against real questions
// from paper_case's induction.

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/dialog/review.h"
#include "framework/dialog/session.h"
#include "framework/induction/induce.h"
#include "oracles/accept_all_oracle.h"
#include "oracles/matching.h"
#include "oracles/noisy_oracle.h"
#include "oracles/perfect_oracle.h"
#include "oracles/registry.h"
#include "oracles/scripted_oracle.h"

namespace rpd::oracles {
namespace {

using ::testing::HasSubstr;

world::Scenario PaperCase() {
  return world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/paper_case.yaml");
}

// the answers are used unchecked: these tests are about reading them (the checks are tested in
// tests/induction/answer_check_test.cc)
void Induce(dialog::Oracle& oracle) {
  const world::Scenario s = PaperCase();
  dialog::Session session(oracle);
  induction::InductionOptions options;
  options.check_answers = false;
  induction::Induce(s.world, induction::GroundTruthFromScenario(s), session, options);
}

std::string ErrorOf(const std::string& answers) {
  try {
    ScriptedOracle oracle(answers, "answers.yaml");
    Induce(oracle);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

const char* kOg1 =
    "intention:\n"
    "  - group: OG1\n"
    "    select: [\"in(cyl1,shelf9)\"]\n";

TEST(ScriptedOracleTest, UnknownKeyIsAConfigErrorWithPosition) {
  EXPECT_THAT(ErrorOf("intention:\n  - group: OG1\n    select: []\n    selct: []\n"),
              HasSubstr("answers.yaml:4:5: intention[0].selct: unknown key"));
}

TEST(ScriptedOracleTest, YamlSyntaxErrorNamesThePosition) {
  EXPECT_THAT(ErrorOf("intention: [\n"), HasSubstr("answers.yaml:"));
}

TEST(ScriptedOracleTest, AtomNotOfferedNamesFileLineColumnAndWhatWasOffered) {
  const std::string e = ErrorOf(
      "intention:\n"
      "  - group: OG1\n"
      "    select: [\"in(cyl1,shelf9)\", \"in(cyl1,shelf10)\"]\n");
  EXPECT_THAT(e, HasSubstr("answers.yaml:3:33: intention[0].select[1]: 'in(cyl1,shelf10)' was not "
                           "offered for OG1 (cyl1); offered: position(cyl1,(-68 240 530))"));
}

TEST(ScriptedOracleTest, ContradictoryAnswersAreErrors) {
  EXPECT_THAT(ErrorOf("intention:\n"
                      "  - group: OG1\n"
                      "    select: [\"in(cyl1,shelf9)\"]\n"
                      "    reject: [\"in(cyl1,shelf9)\"]\n"),
              HasSubstr("answers.yaml:4:14: intention[0].reject[0]: contradictory answers: "
                        "'in(cyl1,shelf9)' is in both select and reject"));
  EXPECT_THAT(ErrorOf(std::string(kOg1) + "  - group: OG1\n    select: []\n"),
              HasSubstr("answers.yaml:4:5: intention[1]: contradictory answers: OG1 is answered "
                        "twice"));
  EXPECT_THAT(ErrorOf("intention:\n"
                      "  - group: OG1\n"
                      "    select: [\"in(cyl1,shelf9)\", \"in(cyl1, shelf9)\"]\n"),
              HasSubstr("intention[0].select[1]: contradictory answers: 'in(cyl1, shelf9)' is "
                        "listed twice"));
}

// `attempt: N` answers the N-th ask of a question; later asks reuse the highest attempt below
TEST(ScriptedOracleTest, AttemptsAnswerTheReasks) {
  ScriptedOracle oracle(
      "intention:\n"
      "  - {group: OG1, select: [\"in(cyl1,shelf9)\"]}\n"
      "  - {group: OG1, attempt: 3, select: []}\n"
      "loops:\n"
      "  - {groups: [OG1, OG2], accept: false}\n"
      "  - {groups: [OG1, OG2], attempt: 2, accept: true, kind: while, condition: "
      "\"on(?c,tray)\"}\n",
      "answers.yaml");
  dialog::IntentionQuestion q;
  q.group_name = "OG1";
  q.object = "cyl1";
  q.atoms = {ParseLiteral("in(cyl1,shelf9)", "atom")};
  const std::vector<std::vector<int>> expected = {{0}, {0}, {}, {}, {}};
  for (int attempt = 0; attempt < 5; ++attempt) {
    q.reask.attempt = attempt;
    EXPECT_EQ(oracle.Answer(q).selected, expected[attempt]) << "attempt " << attempt;
  }
  dialog::LoopQuestion lq;
  lq.group_names = {"OG1", "OG2"};
  EXPECT_FALSE(oracle.Answer(lq).accept);
  lq.reask.attempt = 1;
  EXPECT_TRUE(oracle.Answer(lq).accept);
  lq.reask.attempt = 4;
  EXPECT_EQ(oracle.Answer(lq).condition, "on(?c,tray)");
  // only a later attempt: the first ask has no answer
  ScriptedOracle late("intention:\n  - {group: OG1, attempt: 2, select: []}\n", "answers.yaml");
  q.reask.attempt = 0;
  EXPECT_THROW(late.Answer(q), ConfigError);
  // two entries for one attempt contradict each other
  EXPECT_THAT(ErrorOf("intention:\n"
                      "  - {group: OG1, select: []}\n"
                      "  - {group: OG1, attempt: 1, select: []}\n"),
              HasSubstr("answers.yaml:3:5: intention[1]: contradictory answers: OG1 is answered "
                        "twice for attempt 1 (also by intention[0])"));
  EXPECT_THAT(ErrorOf("intention:\n  - {group: OG1, attempt: 0, select: []}\n"),
              HasSubstr("answers.yaml:2:"));
}

// place answers (issue 16) take attempts too: next_to first, free on the re-asks; a meaning that
// was not offered is located; two entries for one attempt contradict each other
TEST(ScriptedOracleTest, PlaceAnswersTakeAttempts) {
  ScriptedOracle oracle(
      "places:\n"
      "  - {group: OG2, meaning: next_to}\n"
      "  - {group: OG2, attempt: 2, meaning: free}\n",
      "answers.yaml");
  dialog::PlaceQuestion q;
  q.group = 1;
  q.group_name = "OG2";
  q.object = "b2";
  q.support = "tray";
  q.previous = "b1";
  q.options = {{"point", ""}, {"free", "tray"}, {"next_to", "previous"}};
  const std::vector<int> expected = {2, 1, 1};
  for (int attempt = 0; attempt < 3; ++attempt) {
    q.reask.attempt = attempt;
    EXPECT_EQ(oracle.Answer(q).choice, expected[static_cast<size_t>(attempt)])
        << "attempt " << attempt;
  }
  q.group_name = "OG3";  // no entry: the proposal (the point)
  EXPECT_EQ(oracle.Answer(q).choice, 0);
  q.group_name = "OG2";
  q.reask.attempt = 0;
  q.options = {{"point", ""}, {"free", "tray"}};
  try {
    oracle.Answer(q);
    ADD_FAILURE() << "a meaning that was not offered was used";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("answers.yaml:2:27: places[0].meaning: expected one of the "
                                    "offered meanings (point, free on tray); got 'next_to'"));
  }
  ScriptedOracle twice(
      "places:\n  - {group: OG2, meaning: free}\n  - {group: OG2, attempt: 1, meaning: point}\n",
      "answers.yaml");
  try {
    twice.Answer(q);
    ADD_FAILURE() << "two answers for one attempt were used";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("places[1]: contradictory answers: OG2 is answered twice for "
                                    "attempt 1 (also by places[0])"));
  }
  EXPECT_THAT(ErrorOf("places:\n  - {group: OG2, meaning: beside}\n"),
              HasSubstr("answers.yaml:2:27: places[0].meaning: expected one of [point, free, "
                        "on_top, next_to]; got 'beside'"));
}

TEST(ScriptedOracleTest, MissingAnswerIsAnError) {
  EXPECT_THAT(ErrorOf(kOg1),
              HasSubstr("answers.yaml: no answer for the intention question about OG2 (cub1)"));
}

TEST(ScriptedOracleTest, TextThatIsNotALiteralIsAnError) {
  EXPECT_THAT(ErrorOf("intention:\n  - group: OG1\n    select: [\"in(cyl1,\"]\n"),
              HasSubstr("answers.yaml:3:14: intention[0].select[0]: expected one literal of the "
                        "planning language; got 'in(cyl1,'"));
}

TEST(ScriptedOracleTest, BadVariablesAreErrors) {
  const std::string head =
      "intention:\n"
      "  - group: OG1\n"
      "    select: []\n"
      "    variables: [{constant: ";
  EXPECT_THAT(ErrorOf(head + "\"(1 2 3)\", name: p}]\n"),
              HasSubstr("answers.yaml:4:17: intention[0].variables[0]: constant '(1 2 3)' was not "
                        "offered for OG1 (cyl1)"));
  EXPECT_THAT(ErrorOf(head + "\"cyl1\", name: \"9x\"}]\n"),
              HasSubstr("intention[0].variables[0].name: expected a variable name"));
  EXPECT_THAT(ErrorOf(head + "\"cyl1\", name: a}, {constant: cyl1, name: b}]\n"),
              HasSubstr("contradictory answers: constant 'cyl1' is made a variable twice"));
}

// the seed's Figure 11 answers (tests/data/induction/paper_case_answers.yaml) with `criteria`
// replaced
std::string PaperCaseAnswers(const std::string& criteria) {
  return "intention:\n"
         "  - group: OG1\n"
         "    select: [\"position(cyl1,(-68 240 530))\", \"in(cyl1,shelf9)\", "
         "\"type(cyl1,cylinder)\"]\n"
         "  - {group: OG2, select: []}\n"
         "  - {group: OG3, select: []}\n"
         "  - group: OG4\n"
         "    select: [\"position(cyl2,(-70 180 530))\", \"in(cyl2,shelf10)\", "
         "\"type(cyl2,cylinder)\"]\n"
         "criteria:\n" +
         criteria;
}
const char* kOg2Criterion = "  - {group: OG2, keep: [\"in(cub1,shelf10)\", \"type(cub1,cube)\"]}\n";

TEST(ScriptedOracleTest, TwoConstantsGivenOneVariableNameAreContradictory) {
  // cyl1's and cyl2's start positions both named p1, in two questions
  const std::string e =
      ErrorOf(PaperCaseAnswers("  - group: OG1\n"
                               "    keep: [\"on(cyl1,tray)\", \"type(cyl1,cylinder)\"]\n"
                               "    variables: [{constant: \"(220 225 460)\", name: p1}]\n" +
                               std::string(kOg2Criterion) +
                               "  - group: OG4\n"
                               "    keep: [\"on(cyl2,tray)\", \"type(cyl2,cylinder)\"]\n"
                               "    variables: [{constant: \"(307 65 460)\", name: p1}]\n"));
  EXPECT_THAT(e, HasSubstr("answers.yaml:15:17: criteria[2].variables[0]: contradictory answers: "
                           "constants '(220 225 460)' and '(307 65 460)' are both named 'p1' (the "
                           "first at answers.yaml:11:17)"))
      << e;
}

TEST(ScriptedOracleTest, OneConstantGivenTwoVariableNamesInTwoQuestionsIsContradictory) {
  std::string answers = PaperCaseAnswers(
      "  - group: OG1\n"
      "    keep: [\"on(cyl1,tray)\", \"type(cyl1,cylinder)\"]\n"
      "    variables: [{constant: cyl1, name: d}]\n" +
      std::string(kOg2Criterion) +
      "  - {group: OG4, keep: [\"on(cyl2,tray)\", \"type(cyl2,cylinder)\"]}\n");
  answers.replace(answers.find("\"type(cyl1,cylinder)\"]\n"), 23,
                  "\"type(cyl1,cylinder)\"]\n    variables: [{constant: cyl1, name: c}]\n");
  const std::string e = ErrorOf(answers);
  EXPECT_THAT(e, HasSubstr("criteria[0].variables[0]: contradictory answers: constant 'cyl1' is "
                           "named 'd' here and 'c' at answers.yaml:4:17"))
      << e;
}

TEST(ScriptedOracleTest, KeepingAndDroppingOneCriterionLiteralIsContradictory) {
  const std::string e =
      ErrorOf(PaperCaseAnswers("  - group: OG1\n"
                               "    keep: [\"on(cyl1,tray)\", \"type(cyl1,cylinder)\"]\n"
                               "    drop: [\"grip_counts(cyl1,2692)\", \"on(cyl1, tray)\"]\n"));
  EXPECT_THAT(e, HasSubstr("answers.yaml:11:38: criteria[0].drop[1]: contradictory answers: "
                           "'on(cyl1, tray)' is in both keep and drop"))
      << e;
}

TEST(ScriptedOracleTest, ALoopQuestionWithoutAnAnswerIsAnError) {
  const world::Scenario s =
      world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/pallet.yaml");
  std::string answers = "intention:\n";
  for (int k = 1; k <= 3; ++k) {
    answers += fmt::format("  - {{group: OG{0}, select: [\"in(cub{0},slot{0})\"]}}\n", k);
  }
  answers += "criteria:\n";
  for (int k = 1; k <= 3; ++k) {
    answers += fmt::format("  - {{group: OG{0}, keep: [\"on(cub{0},tray)\"]}}\n", k);
  }
  try {
    ScriptedOracle oracle(answers, "answers.yaml");
    dialog::Session session(oracle);
    induction::InductionOptions options;
    options.check_answers = false;  // the intention names no type: it would be asked again
    induction::Induce(s.world, induction::GroundTruthFromScenario(s), session, options);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("answers.yaml: no answer for the loop question about OG1-OG3"));
  }
}

// the induction itself refuses contradictory variables, whatever oracle gave them
class RenamingOracle : public PerfectOracle {
 public:
  using PerfectOracle::Answer;
  using PerfectOracle::PerfectOracle;
  std::string criteria_variables;              // renames every variable of the criteria answers
  std::string cyl1_intention, cyl1_criterion;  // names cyl1 in OG1's questions
  dialog::IntentionAnswer Answer(const dialog::IntentionQuestion& q) override {
    auto a = PerfectOracle::Answer(q);
    Name(q.constants, cyl1_intention, &a.variables);
    return a;
  }
  dialog::CriterionAnswer Answer(const dialog::CriterionQuestion& q) override {
    auto a = PerfectOracle::Answer(q);
    if (!criteria_variables.empty()) {
      for (auto& v : a.variables) v.variable = criteria_variables;
    }
    Name(q.constants, cyl1_criterion, &a.variables);
    return a;
  }

 private:
  static void Name(const std::vector<language::Term>& constants, const std::string& name,
                   std::vector<dialog::VariableChoice>* out) {
    if (name.empty()) return;
    for (size_t i = 0; i < constants.size(); ++i) {
      if (constants[i].is_symbol() && constants[i].name() == "cyl1") {
        out->push_back({static_cast<int>(i), name});
      }
    }
  }
};

std::string InductionErrorOf(RenamingOracle& oracle) {
  try {
    Induce(oracle);
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

TEST(InductionVariablesTest, ContradictoryVariablesFromAnyOracleAreDataErrors) {
  {
    RenamingOracle oracle(PaperCase(), {});
    oracle.criteria_variables = "x";  // both start positions (OG1's and OG4's criteria) -> ?x
    EXPECT_THAT(InductionErrorOf(oracle),
                HasSubstr("the constants (220 225 460) and (307 65 460) were both made variable "
                          "?x: contradictory answers"));
  }
  {
    RenamingOracle oracle(PaperCase(), {});
    oracle.cyl1_intention = "c";  // cyl1 -> ?c in OG1's intention, ?d in its criterion
    oracle.cyl1_criterion = "d";
    EXPECT_THAT(InductionErrorOf(oracle),
                HasSubstr("the constant cyl1 was made variable ?c and ?d: contradictory answers"));
  }
  {
    RenamingOracle oracle(PaperCase(), {});
    oracle.cyl1_intention = "c";  // the same name twice is no contradiction
    oracle.cyl1_criterion = "c";
    EXPECT_EQ(InductionErrorOf(oracle), "no error");
  }
}

TEST(ScriptedOracleTest, MissingFileIsAnIoError) {
  try {
    ScriptedOracle oracle(ScriptedOracleOptions{"/nonexistent/answers.yaml"});
    FAIL();
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/answers.yaml"));
  }
}

TEST(NoisyOracleTest, SameSeedSameAnswersAndZeroRateIsPerfect) {
  const world::Scenario s = PaperCase();
  auto run = [&](dialog::Oracle& oracle) {
    dialog::Session session(oracle);
    const auto r = induction::Induce(s.world, induction::GroundTruthFromScenario(s), session);
    return dialog::FormatTranscript(session.transcript());
  };
  NoisyOracleOptions o;
  o.seed = 42;
  o.error_rate = 0.3;
  NoisyOracle a(s, {}, o), b(s, {}, o);
  EXPECT_EQ(run(a), run(b));
  o.seed = 43;
  NoisyOracle c(s, {}, o);
  EXPECT_NE(run(a), run(c));
  o.error_rate = 0.0;
  NoisyOracle zero(s, {}, o);
  PerfectOracle perfect(s, {});
  std::string zt = run(zero), pt = run(perfect);
  zt.replace(zt.find("noisy"), 5, "perfect");
  EXPECT_EQ(zt, pt);
}

// each answered item (intention atom, criterion literal, offered constant, loop acceptance) is
// flipped with probability p: over many items the flip count is binomial(n, p); the bound is 5
// standard deviations (a false failure has probability < 1e-6)
TEST(NoisyOracleTest, ItemsFlipAtTheErrorRate) {
  const char* env = std::getenv("RPD_TEST_SEED");
  const std::uint64_t seed = env ? std::strtoull(env, nullptr, 10) : 20240607;
  std::cout << "RPD_TEST_SEED=" << seed << "\n";
  const world::Scenario s = PaperCase();
  const int n = 2000;  // items per question type
  dialog::IntentionQuestion iq;
  iq.group_name = "OG1";
  iq.object = "o1";
  dialog::CriterionQuestion cq;
  cq.group_name = "OG1";
  cq.object = "o1";
  for (int i = 0; i < n; ++i) {
    const std::string o = fmt::format("o{}", i + 1);
    iq.atoms.push_back(ParseLiteral(fmt::format("type({},cube)", o), "atom"));
    iq.constants.push_back(language::Term::Symbol(o));
    iq.suggested_names.push_back(o);
    cq.literals.push_back(ParseLiteral(fmt::format("on({},tray)", o), "literal"));
    cq.constants = iq.constants;
    cq.suggested_names = iq.suggested_names;
  }
  // the paper_case intention and criteria concern other objects, and no loop: the perfect
  // answer selects and names nothing, keeps every relational literal (no criteria entry) and
  // rejects the loop, so every item selected, named, dropped or accepted is a flip
  PerfectOracle perfect(s, {});
  ASSERT_TRUE(perfect.Answer(iq).selected.empty());
  ASSERT_TRUE(perfect.Answer(iq).variables.empty());
  ASSERT_EQ(perfect.Answer(cq).keep.size(), static_cast<size_t>(n));
  ASSERT_TRUE(perfect.Answer(cq).variables.empty());
  const double p = 0.2;
  NoisyOracleOptions o;
  o.seed = seed;
  o.key = "statistics";
  o.error_rate = p;
  o.reask = "redraw";  // the loop's flips below: one question asked again and again, drawn anew
  NoisyOracle noisy(s, {}, o);
  const dialog::IntentionAnswer ia = noisy.Answer(iq);
  const dialog::CriterionAnswer ca = noisy.Answer(cq);
  int loops_accepted = 0;
  dialog::LoopQuestion lq;
  lq.groups = {0, 1};
  lq.group_names = {"OG1", "OG2"};
  lq.proposal = "on(?v1,tray)";
  ASSERT_FALSE(perfect.Answer(lq).accept);
  for (int i = 0; i < n; ++i) {
    lq.reask.attempt = i;  // each ask draws anew (one loop question asked again and again)
    const dialog::LoopAnswer la = noisy.Answer(lq);
    if (la.accept) {
      ++loops_accepted;
      EXPECT_EQ(la.condition, lq.proposal);
    }
  }
  const double mean = n * p, bound = 5 * std::sqrt(n * p * (1 - p));
  for (const auto& [what, count] :
       std::vector<std::pair<std::string, double>>{{"intention atoms", ia.selected.size()},
                                                   {"intention constants", ia.variables.size()},
                                                   {"criterion literals", n - ca.keep.size()},
                                                   {"criterion constants", ca.variables.size()},
                                                   {"loop acceptances", loops_accepted}}) {
    EXPECT_NEAR(count, mean, bound) << what << " flipped, of " << n << " at p = " << p;
  }
  // a flipped constant gets its suggested name
  for (const auto& v : ia.variables) EXPECT_EQ(v.variable, iq.suggested_names[v.constant]);
  // and without flip_variables no constant is named
  o.flip_variables = false;
  NoisyOracle fixed(s, {}, o);
  EXPECT_TRUE(fixed.Answer(iq).variables.empty());
  EXPECT_NEAR(static_cast<double>(fixed.Answer(iq).selected.size()), mean, bound);
}

// the errors are drawn per ask: the same (seed, key, question, attempt) gives the same answer, in
// any order and whatever else was asked; a re-ask (another attempt) is answered anew (redraw)
TEST(NoisyOracleTest, ReaskedQuestionsAreAnsweredAnewAndDeterministically) {
  const world::Scenario s = PaperCase();
  dialog::IntentionQuestion og1, og4;
  og1.group_name = "OG1";
  og1.object = "cyl1";
  og4.group_name = "OG4";
  og4.object = "cyl2";
  for (int i = 0; i < 40; ++i) {
    og1.atoms.push_back(ParseLiteral(fmt::format("type(o{},cube)", i), "atom"));
    og1.constants.push_back(language::Term::Symbol(fmt::format("o{}", i)));
    og1.suggested_names.push_back(fmt::format("o{}", i));
  }
  og4.atoms = og1.atoms;
  og4.constants = og1.constants;
  og4.suggested_names = og1.suggested_names;
  NoisyOracleOptions o;
  o.seed = 7;
  o.error_rate = 0.3;
  o.reask = "redraw";
  const auto answer = [](NoisyOracle& oracle, dialog::IntentionQuestion q, int attempt) {
    q.reask.attempt = attempt;
    q.reask.reason = attempt ? "some reason" : "";
    const dialog::IntentionAnswer a = oracle.Answer(q);
    std::string text;
    for (int i : a.selected) text += fmt::format("{} ", i);
    for (const auto& v : a.variables) text += fmt::format("?{} ", v.variable);
    return text;
  };
  NoisyOracle a(s, {}, o), b(s, {}, o);
  // a asks OG1 three times, then OG4; b asks OG4 first, then OG1's re-asks in reverse
  const std::string a0 = answer(a, og1, 0), a1 = answer(a, og1, 1), a2 = answer(a, og1, 2);
  const std::string a4 = answer(a, og4, 0);
  EXPECT_EQ(answer(b, og4, 0), a4);
  EXPECT_EQ(answer(b, og1, 2), a2);
  EXPECT_EQ(answer(b, og1, 1), a1);
  EXPECT_EQ(answer(b, og1, 0), a0);
  // re-asks draw anew (80 items at p = 0.3: equal answers by chance have probability ~1e-22)
  EXPECT_NE(a0, a1);
  EXPECT_NE(a1, a2);
  EXPECT_NE(a0, a4);  // another question, another stream
  // the same attempt again: the same answer
  EXPECT_EQ(answer(a, og1, 1), a1);
  o.key = "other";
  NoisyOracle c(s, {}, o);
  EXPECT_NE(answer(c, og1, 0), a0);
}

// the place question draws its flip per ask too (KIND "place"): the same group and attempt give the
// same choice in any order, other attempts and other groups draw anew
TEST(NoisyOracleTest, PlaceFlipsAreDrawnPerAsk) {
  const world::Scenario s = PaperCase();
  NoisyOracleOptions o;
  o.seed = 5;
  o.error_rate = 0.5;
  o.reask = "redraw";
  const auto choices = [&](NoisyOracle& oracle, int attempt, bool reverse) {
    std::vector<int> out(60);
    for (int j = 0; j < 60; ++j) {
      const int i = reverse ? 59 - j : j;
      dialog::PlaceQuestion q;
      q.group = i;
      q.group_name = fmt::format("OG{}", i + 1);
      q.object = "nothing";  // not in the intention: the perfect answer is the point
      q.options = {{"point", ""}, {"free", "tray"}, {"on_top", "previous"}};
      q.reask.attempt = attempt;
      out[static_cast<size_t>(i)] = oracle.Answer(q).choice;
    }
    return out;
  };
  NoisyOracle a(s, {}, o), b(s, {}, o);
  const std::vector<int> a0 = choices(a, 0, false), a1 = choices(a, 1, false);
  EXPECT_EQ(choices(b, 1, true), a1);
  EXPECT_EQ(choices(b, 0, true), a0);
  EXPECT_NE(a0, a1);  // 60 questions at p = 0.5: equal by chance with probability ~1e-18
  int flipped = 0;
  for (int c : a0) {
    EXPECT_GE(c, 0);
    EXPECT_LT(c, 3);
    if (c != 0) ++flipped;
  }
  EXPECT_NEAR(flipped, 30, 5 * std::sqrt(60 * 0.25));
}

// reask: revise (the default): the first ask is redraw's; each re-ask corrects every wrong item
// unless the user slips again (p), and never makes a right item wrong: after k re-asks about
// n p^(k+1) items are still wrong; a kept wrong place is the same wrong option
TEST(NoisyOracleTest, RevisedReaskCorrectsTheWrongItemsOnly) {
  const char* env = std::getenv("RPD_TEST_SEED");
  const std::uint64_t seed = env ? std::strtoull(env, nullptr, 10) : 20240607;
  std::cout << "RPD_TEST_SEED=" << seed << "\n";
  const world::Scenario s = PaperCase();
  const int n = 4000;
  dialog::IntentionQuestion q;
  q.group_name = "OG1";
  q.object = "o1";
  for (int i = 0; i < n; ++i) {
    q.atoms.push_back(ParseLiteral(fmt::format("type(o{},cube)", i), "atom"));  // none intended
  }
  const double p = 0.3;
  NoisyOracleOptions o;
  o.seed = seed;
  o.error_rate = p;
  o.flip_variables = false;
  ASSERT_EQ(o.reask, "revise");
  NoisyOracle revise(s, {}, o);
  o.reask = "redraw";
  NoisyOracle redraw(s, {}, o);
  const auto wrong = [&](NoisyOracle& oracle, int attempt) {
    dialog::IntentionQuestion r = q;
    r.reask.attempt = attempt;
    r.reask.reason = attempt ? "a reason" : "";
    const std::vector<int> v = oracle.Answer(r).selected;  // every selected atom is wrong
    return std::set<int>(v.begin(), v.end());
  };
  EXPECT_EQ(wrong(revise, 0), wrong(redraw, 0));  // the first ask is the same
  std::set<int> before = wrong(revise, 0);
  for (int k = 1; k <= 3; ++k) {
    const std::set<int> now = wrong(revise, k);
    for (int i : now) {
      EXPECT_TRUE(before.count(i)) << "item " << i << " made wrong at re-ask " << k;
    }
    const double mean = n * std::pow(p, k + 1);
    EXPECT_NEAR(static_cast<double>(now.size()), mean, 5 * std::sqrt(mean)) << "re-ask " << k;
    // redraw: as many wrong as on the first ask
    EXPECT_NEAR(static_cast<double>(wrong(redraw, k).size()), n * p,
                5 * std::sqrt(n * p * (1 - p)));
    before = now;
  }
  // a place slip kept over a re-ask is the same wrong option
  int kept = 0;
  for (int g = 0; g < 200; ++g) {
    dialog::PlaceQuestion pq;
    pq.group = g;
    pq.group_name = fmt::format("OG{}", g + 1);
    pq.object = "nothing";  // the perfect answer is the point (option 0)
    pq.options = {{"point", ""}, {"free", "tray"}, {"on_top", "previous"}};
    const int first = revise.Answer(pq).choice;
    pq.reask.attempt = 1;
    const int again = revise.Answer(pq).choice;
    if (first == 0) {
      EXPECT_EQ(again, 0);
    }
    if (again != 0) {
      EXPECT_EQ(again, first);
      ++kept;
    }
  }
  EXPECT_GT(kept, 0);
}

TEST(PerfectOracleTest, ReviewEditsTowardTheGroundTruthWithinTheTolerance) {
  const std::vector<dialog::ReviewItem> truth = {{trace::BoKind::kTransfer, 0, 9},
                                                 {trace::BoKind::kApproach, 10, 16}};
  PerfectOracle oracle(PaperCase(), truth);  // boundary_tolerance 0.3 s
  dialog::SegmentationQuestion q;
  q.items = truth;
  q.sample_rate_hz = 10;
  EXPECT_TRUE(oracle.Answer(q).accept);
  // 3 samples (0.3 s) late: accepted as proposed
  q.items[0].last = 12;
  q.items[1].first = 13;
  EXPECT_TRUE(oracle.Answer(q).accept);
  // 4 samples late and the wrong kind: two edits (a relabel and a move, or as cheap a delete
  // and an insert), never the whole truth
  q.items[0].last = 13;
  q.items[1].first = 14;
  q.items[1].kind = trace::BoKind::kDepart;
  const auto a = oracle.Answer(q);
  EXPECT_FALSE(a.accept);
  EXPECT_EQ(a.edits.size(), 2u);
  EXPECT_EQ(dialog::ApplyEdits(q.items, a.edits), truth);
  // the rate unknown: the boundaries must be exact
  q.items = truth;
  q.items[1].first = 11;
  q.items[0].last = 10;
  q.sample_rate_hz = 0;
  EXPECT_FALSE(oracle.Answer(q).accept);
}

// the noisy oracle overlooks each wrong item at its error rate: about error_rate of the perfect
// oracle's edits are missing from its answers, and what it answers always applies
TEST(NoisyOracleTest, OverlooksWrongItemsAtItsErrorRate) {
  std::vector<dialog::ReviewItem> truth, proposal;
  for (int i = 0; i < 400; ++i) {
    truth.push_back({static_cast<trace::BoKind>(i % 5), 10 * i, 10 * i + 9});
    proposal.push_back(truth.back());
    if (i % 2 == 0) proposal.back().kind = static_cast<trace::BoKind>((i + 1) % 5);
  }
  NoisyOracleOptions o;
  o.error_rate = 0.25;
  o.seed = 11;
  NoisyOracle oracle(PaperCase(), truth, o);
  dialog::SegmentationQuestion q;
  q.items = proposal;
  q.sample_rate_hz = 10;
  const auto a = oracle.Answer(q);
  const double n = 200, p = o.error_rate;
  EXPECT_NEAR(n - static_cast<double>(a.edits.size()), n * p, 5 * std::sqrt(n * p * (1 - p)));
  EXPECT_NO_THROW(dialog::ApplyEdits(q.items, a.edits));
  o.error_rate = 0;
  EXPECT_EQ(NoisyOracle(PaperCase(), truth, o).Answer(q).edits.size(), 200u);
}

TEST(RegistryTest, ListsEveryOracleWithOptionsAndBuildsThem) {
  const auto& reg = OracleRegistry();
  ASSERT_EQ(reg.size(), 5u);
  EXPECT_EQ(reg[1].name, "noisy");
  EXPECT_EQ(reg[1].options[0].path, "error_rate");
  EXPECT_EQ(reg[1].options[0].constraint, "in [0, 1]");
  const world::Scenario s = PaperCase();
  OracleContext ctx;
  ctx.scenario = &s;
  for (const char* name : {"perfect", "noisy", "accept_all", "console"}) {
    OracleConfig c;
    c.kind = name;
    EXPECT_EQ(MakeOracle(c, ctx)->name(), name);
  }
  OracleConfig bad;
  bad.kind = "oracle9";
  EXPECT_THAT(
      [&] { MakeOracle(bad, ctx); },
      ::testing::ThrowsMessage<ConfigError>(HasSubstr(
          "expected one of [perfect, noisy, accept_all, scripted, console]; got 'oracle9'")));
  EXPECT_THAT([&] { core::LoadYamlString<OracleConfig>("kind: scripted\n", "o.yaml"); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("expected scripted.answers")));
  OracleConfig perfect;
  EXPECT_THAT([&] { MakeOracle(perfect, OracleContext{}); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("expected a scenario")));
}

TEST(SessionTest, RejectsAnswersNamingItemsNotOffered) {
  struct Bad : AcceptAllOracle {
    dialog::IntentionAnswer Answer(const dialog::IntentionQuestion& q) override {
      dialog::IntentionAnswer a;
      a.selected = {static_cast<int>(q.atoms.size())};
      return a;
    }
    using AcceptAllOracle::Answer;
  } bad;
  EXPECT_THAT([&] { Induce(bad); },
              ::testing::ThrowsMessage<DataError>(
                  HasSubstr("accept_all oracle: intention OG1: item 5 was not offered (expected "
                            "1..4)")));
}

}  // namespace
}  // namespace rpd::oracles
