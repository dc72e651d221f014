// RPD_TDNN_ISA, the environment variable that chooses the TDNN kernels' instruction set, as a user
// sets it for the rpd executable.

#include <cstdio>
#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/analysis/tdnn.h"
#include "framework/core/atomic_file.h"

namespace rpd::analysis {
namespace {

using ::testing::HasSubstr;

struct RpdRun {
  int status = 0;
  std::string output;
};

// runs `ENV rpd ARGS` with stdout and stderr captured
RpdRun Rpd(const std::string& env, const std::string& args) {
  const std::string command =
      env + " " + std::string(RPD_BINARY_DIR) + "/framework/cli/rpd " + args + " 2>&1";
  RpdRun run;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof(buffer), pipe)) run.output += buffer;
  const int status = pipe ? pclose(pipe) : -1;
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

class TdnnCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        (std::filesystem::temp_directory_path() / ("rpd_tdnn_cli_test_" + std::to_string(getpid())))
            .string();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    ASSERT_EQ(Rpd("", "synthesize-traces --count 2 --seed 1 --out " + dir_ + "/train").status, 0);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // trains a short bank with RPD_TDNN_ISA=isa into MODEL, returns the run
  RpdRun Train(const std::string& isa, const std::string& model) {
    return Rpd("RPD_TDNN_ISA=" + isa, "train --data " + dir_ + "/train --segmenter tdnn -o " +
                                          dir_ + "/" + model + " --epochs-scale 0.01");
  }
  std::string dir_;
};

TEST_F(TdnnCliTest, InstructionSetFromTheEnvironment) {
  const RpdRun bad = Train("avx3", "bad.json");
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.output, HasSubstr("rpd: environment variable RPD_TDNN_ISA: expected one of "
                                    "generic, avx2, avx512; got 'avx3'"));
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/bad.json"));

  // the portable path trains everywhere; an empty value means the default
  const RpdRun generic = Train("generic", "generic.json");
  ASSERT_EQ(generic.status, 0) << generic.output;
  ASSERT_EQ(Train("", "default.json").status, 0);
  const RpdRun segment = Rpd("RPD_TDNN_ISA=generic", "segment --model " + dir_ + "/default.json " +
                                                         dir_ + "/train/synthetic_000.csv");
  ASSERT_EQ(segment.status, 0) << segment.output;
  EXPECT_THAT(segment.output, ::testing::StartsWith("(0 0) transfer(("));

  if (TdnnIsaAvailable(TdnnIsa::kAvx2) && TdnnIsaAvailable(TdnnIsa::kAvx512)) {
    ASSERT_EQ(Train("avx2", "avx2.json").status, 0);
    ASSERT_EQ(Train("avx512", "avx512.json").status, 0);
    EXPECT_EQ(core::ReadFile(dir_ + "/avx2.json"), core::ReadFile(dir_ + "/avx512.json"));
    EXPECT_EQ(core::ReadFile(dir_ + "/avx512.json"), core::ReadFile(dir_ + "/default.json"));
  } else {
    const TdnnIsa missing = TdnnIsaAvailable(TdnnIsa::kAvx2) ? TdnnIsa::kAvx512 : TdnnIsa::kAvx2;
    const RpdRun run = Train(std::string(TdnnIsaName(missing)), "missing.json");
    EXPECT_EQ(run.status, 2);
    EXPECT_THAT(run.output, HasSubstr("is not available on this CPU or build"));
  }
}

}  // namespace
}  // namespace rpd::analysis
