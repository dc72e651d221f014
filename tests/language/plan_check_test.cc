// `rpd plan check`'s work (CheckDocumentText): normalized output, exit codes and messages.

#include "framework/language/plan_check.h"

#include <string>

#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"

namespace rpd::language {
namespace {

TEST(PlanCheckTest, PrintsTheNormalizedDocument) {
  const CheckResult r = CheckDocumentText("((q(b) ^ p(a)) v q(b) ^ p(a) ^ r(c))", "c.cond");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output, "q(b) ^ p(a)\n");
  EXPECT_EQ(r.errors, "");
  CheckOptions canonical;
  canonical.canonical = true;
  EXPECT_EQ(CheckDocumentText("r(c) v (q(b) ^ p(a))", "c.cond", canonical).output,
            "(p(a) ^ q(b))\nv r(c)\n");
}

TEST(PlanCheckTest, Figure12PlanIsValid) {
  const std::string path = std::string(RPD_SOURCE_DIR) + "/tests/data/language/fig12_plan.plan";
  const CheckResult r = CheckDocumentText(core::ReadFile(path), "fig12_plan.plan");
  EXPECT_EQ(r.exit_code, 0) << r.errors;
  EXPECT_NE(r.output.find("    if not space(cylinder,(-70 180 530)) then OG2 ;\n"),
            std::string::npos);
  // and through JSON
  CheckOptions json;
  json.json = true;
  const CheckResult j = CheckDocumentText(core::ReadFile(path), "fig12_plan.plan", json);
  const CheckResult back = CheckDocumentText(j.output, "fig12_plan.json");
  EXPECT_EQ(back.exit_code, 0) << back.errors;
  EXPECT_EQ(back.output, r.output);
}

TEST(PlanCheckTest, ParseErrorsExitTwoWithLocation) {
  const CheckResult r = CheckDocumentText("in(a,b) ^\n ^ x", "bad.cond");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, "");
  EXPECT_EQ(r.errors,
            "bad.cond:2:2: expected a literal (a predicate such as in(a,b), or not, true, false, "
            "'('); got '^'\n");
}

TEST(PlanCheckTest, JsonErrorsExitTwoWithLocation) {
  // a syntax error: nlohmann's byte offset as LINE:COL
  CheckResult r =
      CheckDocumentText("{\n  \"format\": \"rpd-language\",\n  \"version\": 1,,\n}", "bad.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, "");
  EXPECT_EQ(r.errors.rfind("bad.json:3:16: invalid JSON: syntax error while parsing object key", 0),
            0u)
      << r.errors;
  // a structural error: the pointer and the location of the value it names
  r = CheckDocumentText(
      "{\"format\": \"rpd-language\",\n \"version\": 1,\n \"kind\": \"condition\",\n"
      " \"condition\": [[{\"predicate\": \"p\", \"args\": [{\"number\": \"2\"}]}]]}\n",
      "bad.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.errors,
            "bad.json:4:56: /condition/0/0/args/0/number: expected a number; got string\n");
}

TEST(PlanCheckTest, ValidationProblemsExitTwoWithLocation) {
  const CheckResult r = CheckDocumentText(
      "plan main {\n  body:\n    OG1 ;\n    OG9(x)\n}\nplan OG1 { body: }\n", "p.plan");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.errors, "p.plan:4:5: plan 'main': calls 'OG9', which is not defined\n");
}

}  // namespace
}  // namespace rpd::language
