// Text format: the seed's Figures 10-13 parse, print back identically and normalize as expected;
// the seed's own notation normalizes to the canonical one; round trips; exact parse errors; the
// JSON form round-trips.

#include "framework/language/text_format.h"

#include <algorithm>
#include <string>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/language/json_format.h"

namespace rpd::language {
namespace {

std::string DataPath(const std::string& name) {
  return std::string(RPD_SOURCE_DIR) + "/tests/data/language/" + name;
}

// the file without its leading '#' comment lines: what the printer must produce
std::string WithoutHeader(const std::string& text) {
  size_t pos = 0;
  while (pos < text.size() && text[pos] == '#') pos = text.find('\n', pos) + 1;
  return text.substr(pos);
}

class FigureTest : public ::testing::TestWithParam<const char*> {};

TEST_P(FigureTest, ParsesAndPrintsBackIdentically) {
  const std::string text = core::ReadFile(DataPath(GetParam()));
  const Document doc = ParseDocument(text, GetParam());
  EXPECT_EQ(FormatDocument(doc), WithoutHeader(text));
  // JSON round trip
  const Document back = ParseJson(FormatJson(doc), "figure.json");
  EXPECT_EQ(FormatDocument(back), WithoutHeader(text));
  EXPECT_EQ(FormatJson(back), FormatJson(doc));
}

INSTANTIATE_TEST_SUITE_P(SeedFigures, FigureTest,
                         ::testing::Values("fig10_demonstration_post.cond", "fig11_intention.cond",
                                           "fig12_plan.plan", "fig13_plan_pre.cond"));

TEST(TextFormatTest, Figure10AsPrintedBySeedNormalizes) {
  // the seed's text, typos included: type(cyl1,cylinder) twice collapses to one literal
  const Condition c = ParseCondition(
      "(position(cyl1,(-68 240 530)) ^ in(cyl1,shelf9) ^ type(cyl1,cylinder) ^ "
      "space(cylinder,(220 225 460)) ^ position(cub1,(225 205 460)) ^ on(cub1,tray) ^ "
      "type(cub1,cube) ^ position(cub2,(125 245 460)) ^ on(cub2,tray) ^ type(cub2,cube) ^ "
      "space(cube,(-160 130 530)) ^ position(cyl2,(-70 180 530)) ^ in(cyl1,shelf10) ^ "
      "type(cyl1,cylinder) ^ space(cylinder,(307 65 460)))");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.disjuncts()[0].size(), 14u);
  const Condition fixed =
      ParseDocument(core::ReadFile(DataPath("fig10_demonstration_post.cond"))).condition;
  EXPECT_EQ(fixed.disjuncts()[0].size(), 15u);
}

TEST(TextFormatTest, Figure11AsPrintedBySeedNormalizes) {
  // the seed's text as printed (one outer pair of parentheses, no typos): the parentheses are
  // redundant and the document normalizes to the figure file
  const std::string seed =
      "(position(cyl1,(-68 240 530)) ^ in(cyl1,shelf9) ^ type(cyl1,cylinder) ^ "
      "position(cyl2,(-70 180 530)) ^ in(cyl2,shelf10) ^ type(cyl2,cylinder))";
  const std::string expected = WithoutHeader(core::ReadFile(DataPath("fig11_intention.cond")));
  const Document doc = ParseDocument(seed, "fig11_seed.cond");
  ASSERT_EQ(doc.kind, Document::Kind::kCondition);
  ASSERT_EQ(doc.condition.size(), 1u);
  EXPECT_EQ(doc.condition.disjuncts()[0].size(), 6u);
  EXPECT_EQ(FormatDocument(doc), expected);
  // and it is the intended subpart of Figure 10's postcondition: every literal is one of them
  const Condition fig10 =
      ParseDocument(core::ReadFile(DataPath("fig10_demonstration_post.cond"))).condition;
  for (const auto& literal : doc.condition.disjuncts()[0]) {
    EXPECT_NE(std::find(fig10.disjuncts()[0].begin(), fig10.disjuncts()[0].end(), literal),
              fig10.disjuncts()[0].end())
        << FormatCondition(Condition::FromConjunction({literal}));
  }
}

TEST(TextFormatTest, Figure13AsPrintedBySeedNormalizes) {
  // the seed's layout: outer parentheses, and '_' printed for 'v' by the PDF extraction is typed
  // as 'v'; space(cub1, ...) fixed
  const std::string seed =
      "((on(cyl1,tray) ^ type(cyl1,cylinder) ^ space(cylinder,(-68 240 530)) ^ on(cyl2,tray) ^ "
      "type(cyl2,cylinder) ^ space(cylinder,(-70 180 530)))\nv\n(on(cyl1,tray) ^ "
      "type(cyl1,cylinder) ^ space(cylinder,(-68 240 530)) ^ on(cyl2,tray) ^ type(cyl2,cylinder) ^ "
      "in(cub1,shelf10) ^ type(cub1,cube) ^ position(cub1,(-72 170 530)) ^ "
      "space(cube,(225 205 460))))";
  const Condition c = ParseCondition(seed);
  EXPECT_EQ(c.size(), 2u);
  EXPECT_EQ(FormatDocument(Document{Document::Kind::kCondition, c, {}}),
            WithoutHeader(core::ReadFile(DataPath("fig13_plan_pre.cond"))));
  // with the logical symbols
  const Condition u = ParseCondition("(p(a) \xe2\x88\xa7 q(b)) \xe2\x88\xa8 \xc2\xac r(c)");
  EXPECT_EQ(FormatCondition(u), "(p(a) ^ q(b)) v not r(c)");
}

TEST(TextFormatTest, Figure12AsPrintedBySeedNormalizes) {
  const Operator seed =
      ParsePlanFile(
          "plan fig12 { body: OG1 ;; put first cylinder in the shelf\n"
          "if (equal (space(cylinder, (-70 180 530))) nil) OG2 ;; manipulate cube if necessary\n"
          "OG4 ;; put second cylinder in the shelf\n}")
          .plans[0];
  const PlanFile file = ParsePlanFile(core::ReadFile(DataPath("fig12_plan.plan")));
  const Operator* fig12 = file.Find("fig12");
  ASSERT_NE(fig12, nullptr);
  ASSERT_EQ(seed.body.size(), 3u);
  EXPECT_TRUE(seed.body == fig12->body);
  EXPECT_EQ(FormatStep(seed.body[1]), "if not space(cylinder,(-70 180 530)) then OG2");
  EXPECT_TRUE(Validate(file).empty());
  // the plan's structure
  EXPECT_EQ(fig12->pre.size(), 2u);
  EXPECT_EQ(file.Find("OG1")->body.size(), 8u);
  EXPECT_EQ(FormatCondition(file.Find("OG1")->body[2].post), "holds(manipulator,cyl1)");
}

TEST(TextFormatTest, TinyAndHugeNumbers) {
  EXPECT_EQ(FormatCondition(ParseCondition("p(5e-324,1e-400,-1.5e+300)")), "p(5e-324,0,-1.5e+300)");
  EXPECT_EQ(FormatCondition(ParseCondition("p((0.0000004 -0.0000004 1e-300))")), "p((0 0 0))");
}

TEST(TextFormatTest, TermsPrintInMillimetres) {
  EXPECT_EQ(FormatTerm(Term::Position(Eigen::Vector3d(-0.068, 0.24, 0.53))), "(-68 240 530)");
  EXPECT_EQ(FormatTerm(Term::Position(Eigen::Vector3d(0.2205, 1e-9, -0.0))), "(220.5 1e-06 0)");
  Frame f;
  f.p_WT = Eigen::Vector3d(0.22, 0.092, 0.378);
  EXPECT_EQ(FormatTerm(Term::FrameTerm(f)), "(220,92,378)");
  f.q_WT = Eigen::Quaterniond(0, 0, 1, 0);
  EXPECT_EQ(FormatTerm(Term::FrameTerm(f)), "(220,92,378,0,0,1,0)");
  EXPECT_EQ(FormatTerm(Term::Number(2692)), "2692");
  EXPECT_EQ(FormatTerm(Term::Number(-0.0)), "0");
  EXPECT_EQ(FormatTerm(Term::Variable("x")), "?x");
  EXPECT_EQ(FormatMillimetres(0.1 + 0.2), "300");
}

TEST(TextFormatTest, BasicOperationsAsInFigure8) {
  for (const char* text :
       {"transfer((220,92,378),(220,223,402))", "approach((220,223,402),(220,223,429))",
        "grip((220,223,429),(2692))", "depart((220,223,425),(202,255,320))", "ungrip(cyl1)",
        "grip(?o | type(?o,cylinder) ^ on(?o,tray),(220,223,429),(2692))", "transfer(?from,?to)",
        "grip((2692))",
        "[pre: enclosed(cyl1,manipulator); post: holds(manipulator,cyl1)] grip(cyl1)",
        "[post: not holds(manipulator,cyl1)] ungrip(cyl1)",
        "if on(?x,tray) v in(?x,s) then { OG1 ; OG2(?x,(1 2 3)) } else OG3",
        "while type(?x,cube) ^ on(?x,tray) do pick(?x)", "repeat { a ; b } until not on(?x,tray)",
        "if p(a) then { if q(b) then c } else d", "if p(a) then { }"}) {
    const Operator op = ParseStep(text);
    EXPECT_EQ(FormatStep(op), text);
  }
  // the parts of grip print in a fixed order
  EXPECT_EQ(FormatStep(ParseStep("grip((2692),(1,2,3),cyl1)")), "grip(cyl1,(1,2,3),(2692))");
  // dangling else binds to the inner if
  const Operator nested = ParseStep("if p(a) then if q(b) then c else d");
  EXPECT_TRUE(nested.else_body.empty());
  EXPECT_EQ(FormatStep(nested), "if p(a) then { if q(b) then c else d }");
}

TEST(TextFormatTest, ProgramsAndPlanParameters) {
  const Program p = ParseProgram(
      "transfer((0,0,100),(0,0,50))\napproach((0,0,50),(0,0,10)) ; grip((0,0,10),(2692))");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(FormatBasicOperation(p[2]), "grip((0,0,10),(2692))");
  const PlanFile file = ParsePlanFile(
      "plan pick(?o,?f) { pre: on(?o,tray) body: grip(?o) ; transfer(?f,(1,2,3)) }\n"
      "plan main { body: pick(cyl1,(0,0,5)) }");
  EXPECT_EQ(FormatPlanFile(file),
            "plan pick(?o,?f) {\n  pre: on(?o,tray)\n  post: true\n  body:\n    grip(?o) ;\n"
            "    transfer(?f,(1,2,3))\n}\n\nplan main {\n  pre: true\n  post: true\n  body:\n"
            "    pick(cyl1,(0,0,5))\n}\n");
  EXPECT_TRUE(Validate(file).empty());
  const Program flat = FlattenStraightLine(*file.Find("main"), file);
  ASSERT_EQ(flat.size(), 2u);
  EXPECT_EQ(FormatBasicOperation(flat[0]), "grip(cyl1)");
  EXPECT_EQ(FormatBasicOperation(flat[1]), "transfer((0,0,5),(1,2,3))");
}

TEST(TextFormatTest, ValidateFindsProblems) {
  const PlanFile file = ParsePlanFile(
      "plan a { body: b ; c(x) }\nplan b { body: a }\nplan c(?x,?y) { body: grip(?x) }\n"
      "plan a { body: }");
  std::vector<std::string> issues;
  for (const auto& i : Validate(file, {})) {
    issues.push_back(fmt::format("{}:{}: {}", i.line, i.column, i.message));
  }
  EXPECT_EQ(issues,
            (std::vector<std::string>{"4:1: plan 'a' is defined twice",
                                      "1:20: plan 'a': call of 'c': expected 2 arguments; got 1",
                                      "1:1: plans call themselves: a -> b -> a"}))
      << ::testing::PrintToString(issues);
}

struct ErrorCase {
  const char* text;
  const char* message;
};

class ParseErrorTest : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(ParseErrorTest, MessageIsExact) {
  try {
    ParseDocument(GetParam().text, "x.plan");
    FAIL() << "no error for " << GetParam().text;
  } catch (const rpd::ParseError& e) {
    EXPECT_EQ(std::string(e.what()), GetParam().message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Messages, ParseErrorTest,
    ::testing::Values(
        ErrorCase{"",
                  "x.plan:1:1: expected a literal (a predicate such as in(a,b), or not, true, "
                  "false, '('); got end of input"},
        ErrorCase{"in(cyl1,shelf9) ^",
                  "x.plan:1:18: expected a literal (a predicate such as "
                  "in(a,b), or not, true, false, '('); got end of input"},
        ErrorCase{"in(cyl1 shelf9)", "x.plan:1:9: expected ')'; got 'shelf9'"},
        ErrorCase{"in(cyl1,shelf9) in(a,b)",
                  "x.plan:1:17: expected '^', 'v' or end of input; got 'in'"},
        ErrorCase{"position(cyl1,(-68 240))",
                  "x.plan:1:23: expected a number (a position has three); got ')'"},
        ErrorCase{"position(cyl1,(-68 240 530 1))",
                  "x.plan:1:28: expected ')' after three coordinates; got '1'"},
        ErrorCase{"p((1,2))",
                  "x.plan:1:7: expected ',' (a frame has three coordinates, or three "
                  "and a quaternion qw,qx,qy,qz); got ')'"},
        ErrorCase{"p((5))", "x.plan:1:5: expected ','; got ')'"},
        ErrorCase{"p(?)", "x.plan:1:4: expected a variable name after '?'; got ')'"},
        ErrorCase{"p(a) & q(b)",
                  "x.plan:1:6: expected a name, a number, a variable or one of ( ) , ; : [ ] { } ^ "
                  "| v not; got '&'"},
        ErrorCase{"p(1e999)", "x.plan:1:3: expected a finite number; got '1e999'"},
        ErrorCase{"p((1e10 0 0))",
                  "x.plan:1:4: expected coordinates within ±1e9 mm; got "
                  "'10000000000'"},
        ErrorCase{"v(a)",
                  "x.plan:1:1: expected a literal (a predicate such as in(a,b), or not, "
                  "true, false, '('); got 'v'"},
        ErrorCase{"(equal p(a) none)", "x.plan:1:13: expected 'nil'; got 'none'"},
        ErrorCase{"plan x {\n  pre: on(a,b)\n  bdy: grip(a)\n}",
                  "x.plan:3:3: expected 'pre:', 'post:', 'body:' or '}'; got 'bdy'"},
        ErrorCase{"plan x { body: grip(a) ; }", "x.plan:1:26: expected a step after ';'; got '}'"},
        ErrorCase{"plan x { body: transfer((1,2,3)) }", "x.plan:1:32: expected ','; got ')'"},
        ErrorCase{"plan x { body: transfer((1 2 3),(4,5,6)) }",
                  "x.plan:1:28: expected ','; got '2'"},
        ErrorCase{"plan x { body: grip(a,b) }",
                  "x.plan:1:23: expected at most one object; got 'b'"},
        ErrorCase{"plan x { body: while p(a) a }", "x.plan:1:27: expected 'do'; got 'a'"},
        ErrorCase{"plan grip { body: }", "x.plan:1:6: expected a plan name; got 'grip'"},
        ErrorCase{"plan x { body: a }\nfoo",
                  "x.plan:2:1: expected 'plan' or end of input; got "
                  "'foo'"},
        ErrorCase{"plan x { body: [pre: p(a)] }",
                  "x.plan:1:28: expected a step (a basic operation, a plan name, if, while or "
                  "repeat); got '}'"},
        // a plan is not a step: plans are reused by a call of their name
        ErrorCase{"plan x { body: grip(a) ; plan y { body: grip(b) } }",
                  "x.plan:1:26: expected a step (plans are defined at the top level and used by "
                  "a call); got 'plan'"},
        ErrorCase{"plan x {\n  body:\n    plan inner { body: grip(cyl1) }\n}",
                  "x.plan:3:5: expected a step (plans are defined at the top level and used by a "
                  "call); got 'plan'"},
        ErrorCase{"plan x { body: if p(a) { plan y { } } }",
                  "x.plan:1:26: expected a step (plans are defined at the top level and used by "
                  "a call); got 'plan'"},
        ErrorCase{"p((1,0,0,0,0.5,0,0))",
                  "x.plan:1:4: expected a unit quaternion (qw,qx,qy,qz); "
                  "got one of norm 0.5"}));

TEST(ParseErrorTest, DeepNestingIsAnErrorNotACrash) {
  std::string text(5000, '(');
  text += "p(a)";
  text += std::string(5000, ')');
  try {
    ParseCondition(text, "deep");
    FAIL();
  } catch (const rpd::ParseError& e) {
    EXPECT_EQ(std::string(e.what()), "deep:1:201: expected at most 200 levels of nesting; got '('");
  }
}

TEST(JsonFormatTest, RoundTripIsExactInMetres) {
  Document doc;
  doc.kind = Document::Kind::kCondition;
  doc.condition = ParseCondition("position(a,(0.1 0.2 0.3)) ^ not p(?x,2.5) v q((1,2,3,0,1,0,0))");
  const std::string json = FormatJson(doc);
  const Document back = ParseJson(json, "c.json");
  EXPECT_TRUE(back.condition == doc.condition);
  EXPECT_EQ(FormatJson(back), json);
  const auto& t = back.condition.disjuncts()[0][0].atom.args[1];
  EXPECT_EQ(t.position().x(), 0.1 / 1000.0);
}

TEST(JsonFormatTest, ErrorsNameThePath) {
  auto message = [](const char* text) {
    try {
      ParseJson(text, "p.json");
    } catch (const rpd::ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(
      message(
          R"({"format":"rpd-language","version":1,"kind":"plans","plans":[{"kind":"plan","name":"x","body":[{"kind":"basic","bo":{"bo":"grab"}}]}]})"),
      "p.json:1:123: /plans/0/body/0/bo/bo: expected one of grip, ungrip, approach, depart, "
      "transfer; got 'grab'");
  EXPECT_EQ(
      message(
          R"({"format":"rpd-language","version":1,"kind":"condition","condition":[[{"predicate":"p","args":[{"symbol":"a"}],"negatd":true}]]})"),
      "p.json:1:112: /condition/0/0: expected one of the keys [args, negated, predicate]; got "
      "'negatd'");
  EXPECT_EQ(
      message(
          R"({"format":"rpd-language","version":1,"kind":"condition","condition":[[{"predicate":"p","args":[{"position":[1,2]}]}]]})"),
      "p.json:1:108: /condition/0/0/args/0/position: expected 3 numbers; got 2");
  // only what the text format can print is accepted
  EXPECT_EQ(
      message(
          R"({"format":"rpd-language","version":1,"kind":"condition","condition":[[{"predicate":"not","args":[]}]]})"),
      "p.json:1:84: /condition/0/0/predicate: expected a name ([A-Za-z_][A-Za-z0-9_-]*, not a "
      "reserved word); got 'not'");
  EXPECT_EQ(
      message(
          R"({"format":"rpd-language","version":1,"kind":"plans","plans":[{"kind":"plan","name":"x","body":[{"kind":"plan","name":"y","body":[]}]}]})"),
      "p.json:1:104: /plans/0/body/0/kind: expected a step (basic, if, while, repeat, call); got "
      "'plan' (plans are defined at the top level and used by a call)");
  EXPECT_EQ(
      message(
          R"({"format":"rpd-language","version":1,"kind":"plans","plans":[{"kind":"plan","name":"x","body":[{"kind":"basic","bo":{"bo":"grip"}}]}]})"),
      "p.json:1:117: /plans/0/body/0/bo: expected at least one of 'object', 'frame', "
      "'width_counts'; got none");
  EXPECT_EQ(message("{"),
            "p.json:1:2: invalid JSON: syntax error while parsing object key - unexpected end of "
            "input; expected string literal");
  // a number that overflows a double is nlohmann's out_of_range, not a parse_error (found by the
  // fuzzer); it must still be a ParseError naming the file, located at the number
  EXPECT_EQ(message("1e400"), "p.json:1:1: invalid JSON: number overflow parsing '1e400'");
  EXPECT_EQ(message("[1,\n  1e400]"), "p.json:2:3: invalid JSON: number overflow parsing '1e400'");
}

std::string JsonErrorOf(const std::string& text) {
  try {
    ParseJson(text, "p.json");
  } catch (const rpd::ParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(JsonFormatTest, SyntaxErrorsGiveLineAndColumn) {
  // the byte offset nlohmann reports becomes FILE:LINE:COL (1-based line, byte column), the
  // message stays on one line (nlohmann prints a control character read as <U+000A>)
  EXPECT_EQ(JsonErrorOf("{\n  \"format\": x\n}"),
            "p.json:2:13: invalid JSON: syntax error while parsing value - invalid literal; last "
            "read: '\"format\": x'");
  EXPECT_EQ(JsonErrorOf("[1,\n2,,3]"),
            "p.json:2:3: invalid JSON: syntax error while parsing value - unexpected ','; "
            "expected '[', '{', or a literal");
  EXPECT_EQ(JsonErrorOf("{\"a\": 1}\n\n  z"),
            "p.json:3:3: invalid JSON: syntax error while parsing value - invalid literal; last "
            "read: '1}<U+000A><U+000A>  z'; expected end of input");
  EXPECT_EQ(JsonErrorOf(""),
            "p.json:1:1: invalid JSON: syntax error while parsing value - unexpected end of "
            "input; expected '[', '{', or a literal");
}

TEST(JsonFormatTest, StructuralErrorsLocateTheValueOfTheirPointer) {
  // what rpd plan check --json prints, one error put in: the pointer is kept and the value it
  // names is located in the text
  const std::string good = FormatJson(ParseDocument(
      "plan x {\n  body:\n    grip(cyl1) ;\n    transfer((1,2,3),(4,5,6))\n}", "x.plan"));
  ASSERT_NO_THROW(ParseJson(good, "p.json"));
  auto line_column = [](const std::string& text, size_t offset) {
    const size_t line_start = text.rfind('\n', offset - 1) + 1;
    return fmt::format("{}:{}",
                       1 + std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'),
                       offset - line_start + 1);
  };
  std::string bad = good;
  const size_t at = bad.find("\"transfer\"");
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, 10, "\"teleport\"");
  EXPECT_EQ(JsonErrorOf(bad),
            fmt::format("p.json:{}: /plans/0/body/1/bo/bo: expected one of grip, ungrip, approach, "
                        "depart, transfer; got 'teleport'",
                        line_column(bad, at)));
  // an unknown key is located at the key, not at its object
  bad = good;
  const size_t object = bad.find("\"object\"");
  ASSERT_NE(object, std::string::npos);
  bad.replace(object, 8, "\"objekt\"");
  EXPECT_THAT(JsonErrorOf(bad), ::testing::StartsWith(fmt::format(
                                    "p.json:{}: /plans/0/body/0/bo: expected one of the keys [",
                                    line_column(bad, object))));
  EXPECT_THAT(JsonErrorOf(bad), ::testing::EndsWith("; got 'objekt'"));
  // a missing key: the object that lacks it
  EXPECT_EQ(JsonErrorOf("{\n\"format\": \"rpd-language\",\n  \"version\": 1}"),
            "p.json:1:1: /: expected key 'kind'; got none");
  // escaped keys and duplicate keys (the last one counts, as for the reader)
  EXPECT_EQ(JsonErrorOf(
                "{\"format\": \"rpd-language\", \"version\": 1, \"kind\": \"plans\",\n"
                " \"plans\": [1],\n \"pl\\u0061ns\": [{\"kind\": \"plan\", \"name\": \"y\"}, 7]}"),
            "p.json:3:17: /plans/0: expected key 'body'; got none");
  // without the text (a value already parsed), the pointer alone
  try {
    DocumentFromJson(nlohmann::json::parse(R"({"format":"rpd-language","version":2})"), "v.json");
    FAIL();
  } catch (const rpd::ParseError& e) {
    EXPECT_EQ(std::string(e.what()), "v.json: /version: expected 1; got 2");
  }
}

}  // namespace
}  // namespace rpd::language
