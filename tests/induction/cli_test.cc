// `rpd induce` end to end: the seed's example from the command line, with the perfect, scripted
// and console oracles (the console one through a pipe), and its errors.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
#include "framework/induction/knowledge_base.h"
#include "framework/language/text_format.h"

namespace rpd::induction {
namespace {

using ::testing::HasSubstr;

struct RunResult {
  int status = 0;
  std::string out;
};

RunResult Rpd(const std::string& args) {
  const std::string cmd = std::string(RPD_BINARY_DIR) + "/framework/cli/rpd " + args + " 2>&1";
  RunResult r;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  r.status = WEXITSTATUS(pclose(p));
  return r;
}

std::string Dir() {
  const auto d = std::filesystem::temp_directory_path() / ("rpd_induce_cli_" + std::to_string(getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

const std::string kScenario =
    std::string(" --scenario ") + RPD_SOURCE_DIR + "/datasets/scenarios/paper_case.yaml";

TEST(InduceCliTest, PerfectOraclePrintsFigures12And13AndWritesFiles) {
  const std::string d = Dir();
  const RunResult r = Rpd("induce" + kScenario + " --oracle perfect -o " + d + "/plan.txt --transcript " +
                    d + "/t.yaml --kb " + d + "/kb");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("plan (Figure 12):\n  OG1 ; if not space(cylinder,(-70 180 530)) "
                               "then OG2 ; OG4\n"));
  EXPECT_THAT(r.out, HasSubstr("precondition (Figure 13), 2 disjuncts:\n  (on(cyl1,tray)"));
  EXPECT_THAT(r.out, HasSubstr("OG3 superfluous (cub2)"));
  const auto file = language::ParsePlanFile(core::ReadFile(d + "/plan.txt"), "plan.txt");
  EXPECT_EQ(file.plans.size(), 4u);
  EXPECT_THAT(core::ReadFile(d + "/t.yaml"), HasSubstr("oracle: perfect"));
  EXPECT_EQ(KnowledgeBase(d + "/kb").entries().at(0).name, "paper_case");
  std::filesystem::remove_all(d);
}

TEST(InduceCliTest, ScriptedAndConsoleThroughAPipeGiveTheSamePlan) {
  const std::string d = Dir();
  const RunResult s = Rpd("induce" + kScenario + " --oracle scripted --answers " + RPD_SOURCE_DIR +
                    "/tests/data/induction/paper_case_answers.yaml -o " + d + "/plan.txt");
  ASSERT_EQ(s.status, 0) << s.out;
  EXPECT_THAT(s.out, HasSubstr("OG1 ; if not space(cylinder,(-70 180 530)) then OG2 ; OG4"));
  core::WriteFileAtomically(d + "/keys.txt",
                            "1 2 3\n\nnone\n\nnone\n\n1 2 3\n\n3 4\n6\n3 4 5\n\n3 4\n6\n");
  // rpd reads the keystrokes from a pipe
  const std::string cmd = std::string(RPD_BINARY_DIR) + "/framework/cli/rpd induce" + kScenario +
                          " --oracle console -o " + d + "/plan2.txt";
  RunResult c;
  {
    FILE* p = popen(("cat " + d + "/keys.txt | " + cmd + " 2>&1").c_str(), "r");
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) c.out.append(buf, n);
    c.status = WEXITSTATUS(pclose(p));
  }
  ASSERT_EQ(c.status, 0) << c.out;
  EXPECT_THAT(c.out, HasSubstr("OG1 ; if not space(cylinder,(-70 180 530)) then OG2 ; OG4"));
  const RunResult eof = Rpd("induce" + kScenario + " --oracle console -o " + d + "/p3.txt < /dev/null");
  EXPECT_EQ(eof.status, 2);
  EXPECT_THAT(eof.out, HasSubstr("console oracle: end of input while waiting for the intention "
                                 "of OG1"));
  std::filesystem::remove_all(d);
}

TEST(InduceCliTest, UserErrorsExitTwoWithAMessage) {
  const RunResult r = Rpd("induce" + kScenario + " --oracle scripted -o /tmp/x.txt");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("--oracle scripted needs --answers FILE"));
  const RunResult bad = Rpd("induce" + kScenario + " --oracle oracle9 -o /tmp/x.txt");
  EXPECT_NE(bad.status, 0);
}

}  // namespace
}  // namespace rpd::induction
