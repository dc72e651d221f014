// The analysis commands of the rpd executable, run as a user runs them.

#include <cstdio>
#include <filesystem>
#include <string>

#include <unistd.h>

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

}  // namespace
