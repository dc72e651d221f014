// `rpd induce` end to end: the seed's example from the command line, with the perfect, scripted
// and console oracles (the console one through a pipe), the noisy and accept_all oracles, input
// from a trace's ground truth and from a segmented trace (the review first), and its errors.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
#include "framework/dialog/transcript.h"
#include "framework/induction/knowledge_base.h"
#include "framework/language/text_format.h"
#include "framework/trace/bo_sequence_io.h"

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
  const auto d =
      std::filesystem::temp_directory_path() / ("rpd_induce_cli_" + std::to_string(getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

const std::string kScenario =
    std::string(" --scenario ") + RPD_SOURCE_DIR + "/datasets/scenarios/paper_case.yaml";

TEST(InduceCliTest, PerfectOraclePrintsFigures12And13AndWritesFiles) {
  const std::string d = Dir();
  const RunResult r = Rpd("induce" + kScenario + " --oracle perfect -o " + d +
                          "/plan.txt --transcript " + d + "/t.yaml --kb " + d + "/kb");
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
  const RunResult eof =
      Rpd("induce" + kScenario + " --oracle console -o " + d + "/p3.txt < /dev/null");
  EXPECT_EQ(eof.status, 2);
  EXPECT_THAT(eof.out, HasSubstr("console oracle: end of input while waiting for the intention "
                                 "of OG1"));
  std::filesystem::remove_all(d);
}

// one simulated demonstration of paper_case (`rpd generate`, labelled) and a ground-truth
// segmenter model (`rpd train`, an untrained kind), made once for the tests below
struct Demonstration {
  std::string dir, trace, model, rules_model;
  Demonstration() {
    dir = Dir() + "/demo";
    std::filesystem::create_directories(dir);
    const RunResult g =
        Rpd("generate --scenario " + std::string(RPD_SOURCE_DIR) +
            "/datasets/scenarios/paper_case.yaml --count 1 --seed 3 --out " + dir + "/traces");
    EXPECT_EQ(g.status, 0) << g.out;
    trace = dir + "/traces/paper_case_0000.csv";
    model = dir + "/model.json";
    const RunResult t = Rpd("train --data " + dir + "/traces --segmenter ground_truth -o " + model);
    EXPECT_EQ(t.status, 0) << t.out;
    // the rules heuristic: a proposal the review must correct
    rules_model = dir + "/rules.json";
    const RunResult r = Rpd("train --data " + dir + "/traces --segmenter rules -o " + rules_model);
    EXPECT_EQ(r.status, 0) << r.out;
  }
};
const Demonstration& Demo() {
  static const Demonstration d;
  return d;
}

// a simulated demonstration puts the objects a few millimetres off the script's numbers in x and y:
// the structure of Figure 12 with the demonstrated place of cyl2
void ExpectFigure12Structure(const std::string& out) {
  EXPECT_THAT(out, HasSubstr("plan (Figure 12):\n  OG1 ; if not space(cylinder,(-")) << out;
  // the part released a few millimetres above shelf10's floor falls onto it: the place the branch
  // asks to be free is the resting one, at the floor's height (530 mm)
  EXPECT_THAT(out, HasSubstr(" 530)) then OG2 ; OG4\n")) << out;
  EXPECT_THAT(out, HasSubstr("OG1 intended (cyl1), OG2 conditioned (cub1), OG3 superfluous (cub2), "
                             "OG4 intended (cyl2)"));
  EXPECT_THAT(out, HasSubstr("precondition (Figure 13), 2 disjuncts:"));
}

TEST(InduceCliTest, GroundTruthOfATraceGivesTheSeedsPlan) {
  const std::string d = Dir();
  const RunResult r = Rpd("induce" + kScenario + " --ground-truth " + Demo().trace +
                          " --oracle perfect -o " + d + "/gt.txt --transcript " + d + "/gt.yaml");
  ASSERT_EQ(r.status, 0) << r.out;
  ExpectFigure12Structure(r.out);
  // no segmentation review for ground-truth input
  EXPECT_THAT(core::ReadFile(d + "/gt.yaml"), ::testing::Not(HasSubstr("kind: segmentation")));
  EXPECT_EQ(language::ParsePlanFile(core::ReadFile(d + "/gt.txt"), "gt.txt").plans.size(), 4u);
  const RunResult missing = Rpd("induce" + kScenario + " --ground-truth " + d +
                                "/none.csv --oracle perfect -o " + d + "/x.txt");
  EXPECT_NE(missing.status, 0);
  EXPECT_THAT(missing.out, HasSubstr("none.csv"));
}

// a segmented trace is reviewed first; `rpd segment -o BOS` then `rpd induce --bos BOS` is what
// `rpd induce --trace --model` does: the same plan file, transcript and printout, byte for byte
// (the review corrects the segmenter's spans from the trace the BO file names). One test, so the
// demonstration is generated once for both.
TEST(InduceCliTest, SegmentedTraceIsReviewedFirstAndItsBoFileInducesTheSame) {
  const std::string d = Dir() + "/bo_file";
  std::filesystem::create_directories(d);
  const RunResult r =
      Rpd("induce" + kScenario + " --trace " + Demo().trace + " --model " + Demo().model +
          " --oracle perfect -o " + d + "/seg.txt --transcript " + d + "/seg.yaml");
  ASSERT_EQ(r.status, 0) << r.out;
  ExpectFigure12Structure(r.out);
  // the ground-truth segmenter's proposal passes the review as it is (the trace's final
  // standstill after its last BO is not a correction)
  EXPECT_THAT(r.out, ::testing::StartsWith("BO sequence (Figure 8), segmenter ground_truth "
                                           "(model.json, fnv1a64 "));
  const dialog::Transcript t = dialog::LoadTranscript(d + "/seg.yaml");
  ASSERT_FALSE(t.entries.empty());
  EXPECT_EQ(t.entries[0].kind, "segmentation");
  for (size_t i = 1; i < t.entries.size(); ++i) EXPECT_NE(t.entries[i].kind, "segmentation");

  const RunResult printed = Rpd("segment --model " + Demo().model + " " + Demo().trace);
  ASSERT_EQ(printed.status, 0) << printed.out;
  const RunResult seg =
      Rpd("segment --model " + Demo().model + " " + Demo().trace + " -o " + d + "/bos.yaml");
  ASSERT_EQ(seg.status, 0) << seg.out;
  EXPECT_EQ(seg.out, printed.out);  // -o writes the file and still prints Figure 8
  EXPECT_THAT(seg.out, ::testing::StartsWith("(0 0) transfer(("));
  const std::string bos = core::ReadFile(d + "/bos.yaml");
  EXPECT_THAT(bos, ::testing::StartsWith("format: rpd-bo-sequence\nformat_version: 1\nsource: "
                                         "\"segmenter ground_truth (model.json, fnv1a64 "));
  EXPECT_THAT(bos, HasSubstr("\ntrace: ../demo/traces/paper_case_0000.csv\n"));
  const RunResult from_bos =
      Rpd("induce" + kScenario + " --bos " + d + "/bos.yaml --oracle perfect -o " + d +
          "/from_bos.txt --transcript " + d + "/from_bos.yaml");
  ASSERT_EQ(from_bos.status, 0) << from_bos.out;
  EXPECT_EQ(from_bos.out, r.out);
  EXPECT_EQ(core::ReadFile(d + "/from_bos.txt"), core::ReadFile(d + "/seg.txt"));
  EXPECT_EQ(core::ReadFile(d + "/from_bos.yaml"), core::ReadFile(d + "/seg.yaml"));

  // --model without --trace, --trace without --model, and --bos with either, are usage errors
  EXPECT_NE(Rpd("induce" + kScenario + " --model " + Demo().model + " --oracle perfect -o " + d +
                "/x.txt")
                .status,
            0);
  const RunResult no_model = Rpd("induce" + kScenario + " --trace " + Demo().trace +
                                 " --oracle perfect -o " + d + "/x.txt");
  EXPECT_EQ(no_model.status, 2);
  EXPECT_THAT(no_model.out, HasSubstr("--trace needs --model"));
  EXPECT_EQ(Rpd("induce" + kScenario + " --bos " + d + "/bos.yaml --trace " + Demo().trace +
                " --model " + Demo().model + " --oracle perfect -o " + d + "/x.txt")
                .status,
            2);
  EXPECT_FALSE(std::filesystem::exists(d + "/x.txt"));
}

// --bos-out writes the sequence the induction used after the review, with its trace: the BO file
// `rpd train --reviewed` learns from
TEST(InduceCliTest, BosOutWritesTheReviewedSequenceThatTrainReads) {
  const std::string d = Dir() + "/bos_out";
  std::filesystem::create_directories(d);
  const RunResult r =
      Rpd("induce" + kScenario + " --trace " + Demo().trace + " --model " + Demo().rules_model +
          " --oracle perfect -o " + d + "/plan.txt --bos-out " + d + "/reviewed.bos.yaml");
  ASSERT_EQ(r.status, 0) << r.out;
  ExpectFigure12Structure(r.out);
  EXPECT_THAT(r.out, ::testing::StartsWith("BO sequence (Figure 8), review:\n  (0 0) transfer(("));
  const trace::BoSequence bos = trace::ReadBoSequence(d + "/reviewed.bos.yaml");
  EXPECT_EQ(bos.scenario, "paper_case");
  EXPECT_EQ(std::filesystem::weakly_canonical(bos.trace),
            std::filesystem::weakly_canonical(Demo().trace));
  EXPECT_EQ(bos.source, "review");  // the perfect oracle corrected the heuristic's sequence
  EXPECT_FALSE(bos.bos.empty());
  for (const auto& bo : bos.bos) EXPECT_GE(bo.first_sample, 0);
  const RunResult t = Rpd("train --reviewed " + d +
                          "/reviewed.bos.yaml --segmenter tdnn "
                          "--epochs-scale 0.005 -o " +
                          d + "/model.json");
  ASSERT_EQ(t.status, 0) << t.out;
  EXPECT_THAT(t.out, HasSubstr("tdnn on 1 traces (1 with reviewed labels"));
}

TEST(InduceCliTest, MalformedBoFileExitsTwoWithItsPlaceAndWritesNoPlan) {
  const std::string d = Dir() + "/bad_bo_file";
  std::filesystem::create_directories(d);
  core::WriteFileAtomically(
      d + "/bad.yaml",
      "format: rpd-bo-sequence\nformat_version: 1\nsource: script\nbos:\n"
      "  - kind: transfer\n    start: [0, 0, 0.5]\n    end: [0.1, 0, 0.5]\n"
      "  - kind: aproach\n    start: [0.1, 0, 0.5]\n    end: [0.1, 0, 0.4]\n");
  const RunResult r = Rpd("induce" + kScenario + " --bos " + d + "/bad.yaml --oracle perfect -o " +
                          d + "/plan.txt");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr(d + "/bad.yaml:8:11: bos[1].kind: expected one of [transfer, "
                                   "approach, depart, grip, ungrip]; got 'aproach'"));
  EXPECT_FALSE(std::filesystem::exists(d + "/plan.txt"));
  // another scenario's BOs
  core::WriteFileAtomically(d + "/sorting.yaml",
                            "format: rpd-bo-sequence\nformat_version: 1\nsource: script\n"
                            "scenario: sorting\nbos: []\n");
  const RunResult other = Rpd("induce" + kScenario + " --bos " + d +
                              "/sorting.yaml --oracle perfect -o " + d + "/plan.txt");
  EXPECT_EQ(other.status, 2);
  EXPECT_THAT(other.out, HasSubstr("sorting.yaml: expected BOs of scenario 'paper_case'; got "
                                   "'sorting'"));
  EXPECT_FALSE(std::filesystem::exists(d + "/plan.txt"));
  const RunResult missing = Rpd("induce" + kScenario + " --bos " + d +
                                "/none.yaml --oracle perfect -o " + d + "/plan.txt");
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.out, HasSubstr("none.yaml"));
  EXPECT_FALSE(std::filesystem::exists(d + "/plan.txt"));
}

TEST(InduceCliTest, NoisyOracleIsRepeatableForASeed) {
  const std::string d = Dir();
  auto run = [&](const std::string& seed, const std::string& name) {
    const RunResult r =
        Rpd("induce" + kScenario + " --oracle noisy --error-rate 0.3 --seed " + seed + " -o " + d +
            "/" + name + ".txt --transcript " + d + "/" + name + ".yaml");
    EXPECT_NE(r.status, 3) << r.out;  // a plan or an expected refusal, never a crash
    return r.out + core::ReadFile(d + "/" + name + ".yaml");
  };
  const std::string a = run("11", "a"), b = run("11", "b");
  EXPECT_EQ(a, b);
  EXPECT_THAT(a, HasSubstr("oracle: noisy"));
  // some other seed answers differently
  bool differs = false;
  for (int seed = 12; seed < 20 && !differs; ++seed) {
    differs = run(std::to_string(seed), "c") != a;
  }
  EXPECT_TRUE(differs);
  // error rate 0 is the perfect oracle's plan
  const RunResult zero =
      Rpd("induce" + kScenario + " --oracle noisy --error-rate 0 --seed 5 -o " + d + "/z.txt");
  ASSERT_EQ(zero.status, 0) << zero.out;
  EXPECT_THAT(zero.out, HasSubstr("plan (Figure 12):\n  OG1 ; if not space(cylinder,(-70 180 530)) "
                                  "then OG2 ; OG4\n"));
}

TEST(InduceCliTest, AcceptAllKeepsEveryGroup) {
  const std::string d = Dir();
  const RunResult r = Rpd("induce" + kScenario + " --oracle accept_all -o " + d + "/all.txt");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("plan (Figure 12):\n  OG1 ; OG2 ; OG3 ; OG4\n"));
  EXPECT_THAT(r.out, HasSubstr("precondition (Figure 13), 1 disjunct:\n"));
  // 4 intention, 4 criteria, 4 place questions
  EXPECT_THAT(r.out, HasSubstr("dialog (accept_all): 12 questions"));
  EXPECT_THAT(r.out, HasSubstr("0 corrections"));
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
