// Full YAML round trips of the oracles' configs and of the scripted oracle's answers file: every
// field set to a non-default value.

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/core/yaml_archive.h"
#include "oracles/noisy_oracle.h"
#include "oracles/perfect_oracle.h"
#include "oracles/registry.h"
#include "oracles/scripted_oracle.h"
#include "tests/core/config_round_trip.h"

namespace rpd::oracles {
namespace {

using ::testing::HasSubstr;

PerfectOracleOptions NonDefaultPerfect() {
  PerfectOracleOptions p;
  p.position_tolerance = 0.0025;
  p.boundary_tolerance = 0.45;
  return p;
}

NoisyOracleOptions NonDefaultNoisy() {
  NoisyOracleOptions n;
  n.error_rate = 0.125;
  n.seed = 0xfedcba9876543210ULL;  // above 2^63: written and read as an unsigned integer
  n.key = "trial: 3";              // needs quoting
  n.position_tolerance = 1.0 / 3.0 * 0.01;
  n.flip_variables = false;
  n.reask = "redraw";
  n.boundary_tolerance = 0.125;
  return n;
}

ScriptedOracleOptions NonDefaultScriptedOptions() {
  ScriptedOracleOptions s;
  s.answers = RPD_SOURCE_DIR "/tests/data/induction/paper_case_answers.yaml";
  s.position_tolerance = 0.004;
  return s;
}

ScriptedVariable Variable(const std::string& constant, const std::string& name) {
  ScriptedVariable v;
  v.constant = constant;
  v.name = name;
  return v;
}

ScriptedIntention NonDefaultIntention() {
  ScriptedIntention i;
  i.group = "OG1";
  i.attempt = 2;
  i.select = {"position(cyl1,(-68 240 530))", "in(cyl1,shelf9)"};
  i.reject = {"space(cylinder,(220 225 460))"};
  i.variables = {Variable("cyl1", "c")};
  return i;
}

ScriptedCriterion NonDefaultCriterion() {
  ScriptedCriterion c;
  c.group = "OG1";
  c.attempt = 3;
  c.keep = {"on(cyl1,tray)", "type(cyl1,cylinder)"};
  c.drop = {"grip_counts(cyl1,2692)"};
  c.variables = {Variable("(220 225 460)", "p1"), Variable("cyl1", "c")};
  return c;
}

ScriptedLoop NonDefaultLoop() {
  ScriptedLoop l;
  l.attempt = 2;
  l.groups = {"OG1", "OG2", "OG3"};
  l.accept = false;
  l.kind = "while";
  l.condition = "not on(?x,tray)";
  return l;
}

ScriptedEdit Edit(const std::string& edit, int bo, const std::string& kind) {
  ScriptedEdit e;
  e.edit = edit;
  e.bo = bo;
  e.kind = kind;
  return e;
}

// every field away from its default (the fields of other edit kinds are kept, not checked)
ScriptedEdit NonDefaultEdit() {
  ScriptedEdit e = Edit("insert", 4, "grip");
  e.end = true;
  e.first = 61;
  e.last = 62;
  e.to = 70;
  return e;
}

ScriptedSegmentation NonDefaultSegmentation() {
  ScriptedSegmentation s;
  s.accept = false;  // then the edits are required
  s.edits = {Edit("relabel", 2, "approach"), NonDefaultEdit()};
  return s;
}

TEST(OraclesConfigRoundTripTest, PerfectOracleOptions) {
  const PerfectOracleOptions p = NonDefaultPerfect();
  const auto back = core::LoadYamlString<PerfectOracleOptions>(test::ExpectFullRoundTrip(p));
  EXPECT_EQ(back.position_tolerance, 0.0025);
  EXPECT_EQ(back.boundary_tolerance, 0.45);
}

TEST(OraclesConfigRoundTripTest, NoisyOracleOptions) {
  const NoisyOracleOptions n = NonDefaultNoisy();
  const auto back = core::LoadYamlString<NoisyOracleOptions>(test::ExpectFullRoundTrip(n));
  EXPECT_EQ(back.error_rate, n.error_rate);
  EXPECT_EQ(back.seed, n.seed);
  EXPECT_EQ(back.key, n.key);
  EXPECT_EQ(back.position_tolerance, n.position_tolerance);
  EXPECT_FALSE(back.flip_variables);
  EXPECT_EQ(back.reask, "redraw");
}

TEST(OraclesConfigRoundTripTest, ScriptedOracleOptions) {
  const ScriptedOracleOptions s = NonDefaultScriptedOptions();
  const auto back = core::LoadYamlString<ScriptedOracleOptions>(test::ExpectFullRoundTrip(s));
  EXPECT_EQ(back.answers, s.answers);
  EXPECT_EQ(back.position_tolerance, 0.004);
}

TEST(OraclesConfigRoundTripTest, OracleConfigWithEveryOraclesOptions) {
  OracleConfig c;
  c.kind = "scripted";  // needs scripted.answers, which is set
  c.perfect = NonDefaultPerfect();
  c.noisy = NonDefaultNoisy();
  c.scripted = NonDefaultScriptedOptions();
  const auto back = core::LoadYamlString<OracleConfig>(test::ExpectFullRoundTrip(c));
  EXPECT_EQ(back.kind, "scripted");
  EXPECT_EQ(back.perfect.position_tolerance, c.perfect.position_tolerance);
  EXPECT_EQ(back.noisy.seed, c.noisy.seed);
  EXPECT_EQ(back.noisy.key, c.noisy.key);
  EXPECT_EQ(back.scripted.answers, c.scripted.answers);
}

TEST(OraclesConfigRoundTripTest, EachAnswersFileStruct) {
  const auto v =
      core::LoadYamlString<ScriptedVariable>(test::ExpectFullRoundTrip(Variable("cyl1", "c")));
  EXPECT_EQ(v.constant, "cyl1");
  EXPECT_EQ(v.name, "c");

  const ScriptedIntention intention = NonDefaultIntention();
  const auto i = core::LoadYamlString<ScriptedIntention>(test::ExpectFullRoundTrip(intention));
  EXPECT_EQ(i.group, "OG1");
  EXPECT_EQ(i.select, intention.select);
  EXPECT_EQ(i.reject, intention.reject);
  ASSERT_EQ(i.variables.size(), 1u);
  EXPECT_EQ(i.variables[0].name, "c");

  const ScriptedCriterion criterion = NonDefaultCriterion();
  const auto c = core::LoadYamlString<ScriptedCriterion>(test::ExpectFullRoundTrip(criterion));
  EXPECT_EQ(c.keep, criterion.keep);
  EXPECT_EQ(c.drop, criterion.drop);
  ASSERT_EQ(c.variables.size(), 2u);
  EXPECT_EQ(c.variables[0].constant, "(220 225 460)");

  const auto l = core::LoadYamlString<ScriptedLoop>(test::ExpectFullRoundTrip(NonDefaultLoop()));
  EXPECT_EQ(l.groups, NonDefaultLoop().groups);
  EXPECT_FALSE(l.accept);
  EXPECT_EQ(l.kind, "while");
  EXPECT_EQ(l.condition, "not on(?x,tray)");

  const auto r = core::LoadYamlString<ScriptedEdit>(test::ExpectFullRoundTrip(NonDefaultEdit()));
  EXPECT_EQ(r.edit, "insert");
  EXPECT_EQ(r.kind, "grip");
  EXPECT_EQ(r.first, 61);
  EXPECT_EQ(r.last, 62);

  const auto s = core::LoadYamlString<ScriptedSegmentation>(
      test::ExpectFullRoundTrip(NonDefaultSegmentation()));
  EXPECT_FALSE(s.accept);
  ASSERT_EQ(s.edits.size(), 2u);
  EXPECT_EQ(s.edits[0].kind, "approach");
  EXPECT_EQ(s.edits[1].bo, 4);
}

TEST(OraclesConfigRoundTripTest, ScriptedEditsNeedTheirKeys) {
  const auto error = [](const std::string& text) {
    try {
      core::LoadYamlString<ScriptedEdit>(text, "a.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("{edit: relabel, bo: 2}"), HasSubstr("kind: required key for a relabel edit"));
  EXPECT_THAT(error("{edit: insert, bo: 2, kind: grip, first: 3}"),
              HasSubstr("last: required key for a insert edit"));
  EXPECT_THAT(error("{edit: move, to: 3}"), HasSubstr("expected either bo"));
  EXPECT_THAT(error("{edit: move, bo: 1, end: true, to: 3}"), HasSubstr("expected either bo"));
  EXPECT_THAT(error("{edit: move, bo: 1}"), HasSubstr("to: required key for a move edit"));
  EXPECT_THAT(error("{edit: delete}"), HasSubstr("bo: required key for a delete edit"));
  EXPECT_THAT(error("{edit: split, bo: 1}"), HasSubstr("edit"));
  EXPECT_THAT(error("{edit: delete, bo: 0}"), HasSubstr("bo"));
}

TEST(OraclesConfigRoundTripTest, AnswersFileWithEverySection) {
  AnswersFile f;
  f.segmentation = NonDefaultSegmentation();
  f.intention = {NonDefaultIntention()};
  ScriptedIntention og2;
  og2.group = "OG2";  // select: [] is written and read as an empty list
  f.intention.push_back(og2);
  f.criteria = {NonDefaultCriterion()};
  f.loops = {NonDefaultLoop()};
  f.places = {ScriptedPlace{"OG2", "free"}};
  const std::string text = test::ExpectFullRoundTrip(f);
  const auto back = core::LoadYamlString<AnswersFile>(text);
  ASSERT_TRUE(back.segmentation.has_value());
  EXPECT_EQ(back.segmentation->edits.size(), 2u);
  ASSERT_EQ(back.intention.size(), 2u);
  EXPECT_EQ(back.intention[1].group, "OG2");
  EXPECT_TRUE(back.intention[1].select.empty());
  ASSERT_EQ(back.criteria.size(), 1u);
  EXPECT_EQ(back.criteria[0].drop, f.criteria[0].drop);
  ASSERT_EQ(back.places.size(), 1u);
  EXPECT_EQ(back.places[0].meaning, "free");
  ASSERT_EQ(back.loops.size(), 1u);
  EXPECT_EQ(back.loops[0].kind, "while");
  // the written text is an answers file the scripted oracle reads
  EXPECT_NO_THROW(ScriptedOracle(text, "written_answers.yaml"));
  // without a segmentation section it stays absent
  AnswersFile no_segmentation = f;
  no_segmentation.segmentation.reset();
  const auto again =
      core::LoadYamlString<AnswersFile>(core::SaveYamlString(no_segmentation), "again.yaml");
  EXPECT_FALSE(again.segmentation.has_value());
}

std::string OracleConfigErrorOf(const std::string& text) {
  try {
    core::LoadYamlString<OracleConfig>(text, "oracle.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(OraclesConfigRoundTripTest, MalformedOracleConfigsGiveLocatedMessages) {
  EXPECT_EQ(OracleConfigErrorOf("kind: noisy\nnoisy: {error_rate: 0.2, sed: 7}\n"),
            "oracle.yaml:2:26: noisy.sed: unknown key; expected one of [error_rate, seed, key, "
            "position_tolerance, boundary_tolerance, flip_variables, reask]");
  EXPECT_THAT(
      OracleConfigErrorOf("kind: noisy\nnoisy: {reask: maybe}\n"),
      ::testing::AllOf(::testing::HasSubstr("oracle.yaml:2:"), ::testing::HasSubstr("noisy.reask"),
                       ::testing::HasSubstr("revise"), ::testing::HasSubstr("'maybe'")));
  EXPECT_EQ(OracleConfigErrorOf("kind: noisy\nnoisy: {flip_variables: sometimes}\n"),
            "oracle.yaml:2:25: noisy.flip_variables: expected true or false; got 'sometimes'");
  EXPECT_EQ(OracleConfigErrorOf("kind: perfect\nperfect: {position_tolerance: 2}\n"),
            "oracle.yaml:2:31: perfect.position_tolerance: expected a value in [0, 1]; got 2");
}

TEST(OraclesConfigRoundTripTest, MalformedAnswersFileGivesALocatedTypeError) {
  try {
    ScriptedOracle oracle("loops:\n  - {groups: [OG1], accept: maybe}\n", "answers.yaml");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "answers.yaml:2:29: loops[0].accept: expected true or false; got 'maybe'");
  }
}

}  // namespace
}  // namespace rpd::oracles
