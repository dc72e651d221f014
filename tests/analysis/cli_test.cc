// The analysis commands of the rpd executable, run as a user runs them.

#include <cstdio>
#include <filesystem>
#include <string>

#include <unistd.h>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"

namespace {

using ::testing::HasSubstr;

struct RpdRun {
  int status = 0;
  std::string output;
};

// runs `rpd ARGS` with stdout and stderr captured
RpdRun Rpd(const std::string& args) {
  const std::string command = std::string(RPD_BINARY_DIR) + "/framework/cli/rpd " + args + " 2>&1";
  RpdRun run;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof(buffer), pipe)) run.output += buffer;
  const int status = pipe ? pclose(pipe) : -1;
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

class AnalysisCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // one folder per test: ctest runs the tests of this file in parallel
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = (std::filesystem::temp_directory_path() /
            ("rpd_analysis_cli_test_" + name + "_" + std::to_string(getpid())))
               .string();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  std::string dir_;
};

TEST_F(AnalysisCliTest, SynthesizeTrainSegmentEvaluate) {
  ASSERT_EQ(Rpd("synthesize-traces --count 3 --seed 1 --out " + dir_ + "/train").status, 0);
  ASSERT_EQ(Rpd("synthesize-traces --count 2 --seed 2 --out " + dir_ + "/test").status, 0);
  const RpdRun train = Rpd("train --data " + dir_ + "/train --segmenter tdnn_viterbi -o " + dir_ +
                           "/m.json --epochs-scale 0.02 --set min_run=3");
  ASSERT_EQ(train.status, 0) << train.output;
  const RpdRun segment =
      Rpd("segment --model " + dir_ + "/m.json " + dir_ + "/test/synthetic_000.csv");
  ASSERT_EQ(segment.status, 0) << segment.output;
  EXPECT_THAT(segment.output, ::testing::StartsWith("(0 0) transfer(("));
  EXPECT_THAT(segment.output, ::testing::ContainsRegex("\\(3 [0-9]+\\) grip\\(\\(-?[0-9]+,-?[0-9]+,"
                                                       "[0-9]+\\),\\([0-9]+\\)\\)"));
  const RpdRun evaluate =
      Rpd("evaluate-segmenter --per-bo --model " + dir_ + "/m.json --data " + dir_ + "/test");
  ASSERT_EQ(evaluate.status, 0) << evaluate.output;
  EXPECT_THAT(evaluate.output, HasSubstr("| tdnn_viterbi | 2 |"));
  EXPECT_THAT(evaluate.output, HasSubstr("| ungrip |"));
}

TEST_F(AnalysisCliTest, FilterWritesFeaturesOfAMinimalTrace) {
  const std::string trace = dir_ + "/rec.csv";
  rpd::core::WriteFileAtomically(
      trace,
      "t,bowl_x,bowl_y,bowl_z,bowl_rx,bowl_ry,bowl_rz,tcp_x,tcp_y,tcp_z,grip_counts\n"
      "0,0,0,0,0,0,0,0.22,0.223,0.439,4939\n"
      "0.1,0,0,0,0,0,0,0.22,0.223,0.4295,4939\n"
      "0.2,0,0,0,0,0,0,0.22,0.223,0.4296,4939\n"
      "0.3,0,0,0,0,0,0,0.22,0.223,0.4295,3000\n"
      "0.4,0,0,0,0,0,0,0.22,0.223,0.4396,3000\n");
  const RpdRun run = Rpd("filter " + trace + " -o " + dir_ + "/f.csv");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_EQ(rpd::core::ReadFile(dir_ + "/f.csv"),
            // sample 0 is the origin, not a vector (a kept vector is never a zero movement)
            "sample,t,dx,dy,dz,grip_event,distance\n"
            "1,0.1,0,0,-0.009500000000000008,0,0.009500000000000008\n"
            "3,0.3,0,0,0,1,0\n"
            "4,0.4,0,0,0.010099999999999998,0,0.010099999999999998\n");
}

TEST_F(AnalysisCliTest, ErrorsAreReported) {
  const RpdRun missing = Rpd("segment --model " + dir_ + "/none.json " + dir_ + "/none.csv");
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.output, HasSubstr("rpd: "));
  EXPECT_THAT(missing.output, HasSubstr("none.json"));
  const RpdRun bad_option = Rpd("train --data " + dir_ + " --segmenter tdn -o " + dir_ + "/m.json");
  EXPECT_EQ(bad_option.status, 2);
  EXPECT_THAT(bad_option.output, HasSubstr("kind: expected one of"));
}

// rpd train --reviewed: BO files (here a poor segmenter's, as a reviewer would pass them on) label
// the traces they name in place of their ground truth, and every mismatched pair is refused
TEST_F(AnalysisCliTest, TrainLearnsFromReviewedBoFiles) {
  ASSERT_EQ(Rpd("synthesize-traces --count 2 --seed 5 --out " + dir_ + "/train").status, 0);
  ASSERT_EQ(
      Rpd("train --data " + dir_ + "/train --segmenter rules -o " + dir_ + "/rules.json").status,
      0);
  std::filesystem::create_directories(dir_ + "/rev");
  const std::string bos = dir_ + "/rev/synthetic_000.bos.yaml";
  const RpdRun seg =
      Rpd("segment --model " + dir_ + "/rules.json " + dir_ + "/train/synthetic_000.csv -o " + bos);
  ASSERT_EQ(seg.status, 0) << seg.output;
  const std::string tdnn = " --segmenter tdnn --epochs-scale 0.01";
  const RpdRun with = Rpd("train --data " + dir_ + "/train --reviewed " + dir_ + "/rev" + tdnn +
                          " -o " + dir_ + "/with.json");
  ASSERT_EQ(with.status, 0) << with.output;
  EXPECT_THAT(with.output, HasSubstr("rpd train: tdnn on 2 traces (1 with reviewed labels, 1 of "
                                     "them in place of --data labels) -> "));
  const RpdRun without =
      Rpd("train --data " + dir_ + "/train" + tdnn + " -o " + dir_ + "/without.json");
  ASSERT_EQ(without.status, 0) << without.output;
  // the rules' labels are not the ground truth: another model
  EXPECT_NE(rpd::core::ReadFile(dir_ + "/with.json"), rpd::core::ReadFile(dir_ + "/without.json"));
  // a BO file alone: its trace is the training set
  const RpdRun only = Rpd("train --reviewed " + bos + tdnn + " -o " + dir_ + "/only.json");
  ASSERT_EQ(only.status, 0) << only.output;
  EXPECT_THAT(only.output, HasSubstr("tdnn on 1 traces (1 with reviewed labels, 0 of them"));

  const auto refused = [&](const std::string& args, const std::string& message) {
    const RpdRun r = Rpd("train " + args + tdnn + " -o " + dir_ + "/bad.json");
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(message)) << args;
    EXPECT_FALSE(std::filesystem::exists(dir_ + "/bad.json")) << args;
  };
  refused("", "rpd train: expected --data DIR, --reviewed PATH or both; got neither");
  // the BO file of one demonstration named with another's trace
  std::filesystem::create_directories(dir_ + "/other");
  std::string text = rpd::core::ReadFile(bos);
  const std::string key = "trace: ../train/synthetic_000.csv";
  ASSERT_NE(text.find(key), std::string::npos) << text;
  text.replace(text.find(key), key.size(), "trace: ../train/synthetic_001.csv");
  rpd::core::WriteFileAtomically(dir_ + "/other/x.bos.yaml", text);
  refused("--reviewed " + dir_ + "/other/x.bos.yaml", dir_ + "/other/x.bos.yaml:");
  refused("--reviewed " + dir_ + "/other/x.bos.yaml",
          "expected the TCP of " + dir_ + "/train/synthetic_001.csv at sample ");
  // two BO files of one trace
  std::filesystem::create_directories(dir_ + "/twice");
  std::filesystem::copy_file(bos, dir_ + "/twice/a.bos.yaml");
  std::filesystem::copy_file(bos, dir_ + "/twice/b.bos.yaml");
  refused("--reviewed " + dir_ + "/twice",
          dir_ + "/twice/b.bos.yaml: trace: expected a trace no other BO file labels; " + dir_ +
              "/train/synthetic_000.csv is labelled by " + dir_ + "/twice/a.bos.yaml already");
  // a folder without BO files, a path that is nothing
  std::filesystem::create_directories(dir_ + "/empty");
  refused("--reviewed " + dir_ + "/empty",
          "--reviewed " + dir_ + "/empty: expected BO files (*.bos.yaml); got none");
  refused("--reviewed " + dir_ + "/none.bos.yaml",
          "--reviewed " + dir_ + "/none.bos.yaml: expected a BO file or a folder; got nothing");
  // a malformed BO file: the reader's located error
  rpd::core::WriteFileAtomically(dir_ + "/bad.bos.yaml",
                                 "format: rpd-bo-sequence\nformat_version: 2\n");
  refused("--reviewed " + dir_ + "/bad.bos.yaml", dir_ + "/bad.bos.yaml:2:17: format_version");
}

// a recorded trace has no labels: it trains only with a reviewed BO file of it
TEST_F(AnalysisCliTest, AnUnlabelledTraceTrainsWithItsReviewedLabels) {
  std::filesystem::create_directories(dir_ + "/rec");
  const std::string trace = dir_ + "/rec/rec.csv";
  std::string csv =
      "t,bowl_x,bowl_y,bowl_z,bowl_rx,bowl_ry,bowl_rz,tcp_x,tcp_y,tcp_z,grip_counts\n";
  for (int i = 0; i < 30; ++i) {
    // down 10 cm, grip, up 10 cm
    const double z = i < 10 ? 0.5 - 0.01 * i : (i < 20 ? 0.4 : 0.4 + 0.01 * (i - 19));
    csv += fmt::format("{},0,0,0,0,0,0,0.2,0.2,{},{}\n", 0.1 * i, z, i < 15 ? 4939 : 3000);
  }
  rpd::core::WriteFileAtomically(trace, csv);
  const RpdRun unlabelled = Rpd("train --data " + dir_ +
                                "/rec --segmenter tdnn --epochs-scale 0.01 -o " + dir_ + "/m.json");
  EXPECT_EQ(unlabelled.status, 2);
  EXPECT_THAT(unlabelled.output, HasSubstr(trace + ": expected ground-truth labels in every "
                                                   "sample (or a --reviewed BO file of the "
                                                   "trace); got none"));
  ASSERT_EQ(
      Rpd("train --data " + dir_ + "/rec --segmenter rules -o " + dir_ + "/rules.json").status, 0);
  const RpdRun seg =
      Rpd("segment --model " + dir_ + "/rules.json " + trace + " -o " + dir_ + "/rec.bos.yaml");
  ASSERT_EQ(seg.status, 0) << seg.output;
  const RpdRun trained =
      Rpd("train --data " + dir_ + "/rec --reviewed " + dir_ +
          "/rec.bos.yaml --segmenter tdnn --epochs-scale 0.01 -o " + dir_ + "/m.json");
  ASSERT_EQ(trained.status, 0) << trained.output;
  EXPECT_THAT(trained.output, HasSubstr("(1 with reviewed labels, 1 of them in place of"));
}

}  // namespace
