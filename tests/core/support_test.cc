// Errors, files, logging, progress, provenance and config distributions.

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
#include "framework/core/distribution.h"
#include "framework/core/error.h"
#include "framework/core/logging.h"
#include "framework/core/progress.h"
#include "framework/core/provenance.h"

namespace rpd::core {
namespace {

TEST(ErrorTest, FormatLocation) {
  EXPECT_EQ(FormatLocation("a.yaml", 12, 5), "a.yaml:12:5");
  EXPECT_EQ(FormatLocation("a.csv", 3), "a.csv:3");
  EXPECT_EQ(FormatLocation("a.csv"), "a.csv");
}

TEST(ErrorDeathTest, DemandAbortsWithTheMessage) {
  EXPECT_DEATH(RPD_DEMAND(1 + 1 == 3, "arithmetic broke"), "internal error at .*arithmetic broke");
}

TEST(AtomicFileTest, WritesAndReadsBack) {
  const std::string path = testing::TempDir() + "/rpd_atomic.txt";
  WriteFileAtomically(path, "one\n");
  WriteFileAtomically(path, "two\n");
  EXPECT_EQ(ReadFile(path), "two\n");
  // no temporaries are left beside it
  int others = 0;
  for (const auto& e : std::filesystem::directory_iterator(testing::TempDir())) {
    others += e.path().filename().string().rfind("rpd_atomic.txt.tmp", 0) == 0;
  }
  EXPECT_EQ(others, 0);
}

TEST(AtomicFileTest, FailureNamesThePathAndLeavesNothing) {
  try {
    WriteFileAtomically("/nonexistent-folder/x.txt", "data");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), ::testing::StartsWith("/nonexistent-folder/x.txt: cannot create"));
  }
  try {
    ReadFile("/nonexistent-folder/x.txt");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent-folder/x.txt: cannot open for reading: No such file or directory");
  }
}

TEST(LoggingTest, RejectsUnknownLevels) {
  SetLogLevel("info");
  EXPECT_EQ(Logger().level(), spdlog::level::info);
  try {
    SetLogLevel("loud");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--log-level: expected one of [trace, debug, info, warn, error, off]; got 'loud'");
  }
  SetLogLevel("warn");
}

TEST(ProgressTest, RendersABar) {
  EXPECT_EQ(Progress::Render("demos", 5, 10, 1.25, 10), "demos [#####     ] 5/10 50% 1.2s");
  EXPECT_EQ(Progress::Render("x", 0, 0, 0.0, 4), "x [####] 0/0 100% 0.0s");
}

TEST(ProgressTest, SilentWhenDisabledAndDrawsWhenEnabled) {
  std::FILE* quiet = std::tmpfile();
  {
    Progress p(3, "quiet", false, quiet);
    p.Advance(3);
  }
  EXPECT_EQ(std::ftell(quiet), 0);
  std::fclose(quiet);

  std::FILE* loud = std::tmpfile();
  {
    Progress p(2, "loud", true, loud);
    p.Advance(2);
    EXPECT_EQ(p.done(), 2);
  }
  EXPECT_GT(std::ftell(loud), 0);
  std::fclose(loud);
}

TEST(ProvenanceTest, NamesVersionRevisionCompilerAndLibraries) {
  const Provenance p = CoreProvenance();
  std::vector<std::string> names;
  for (const auto& [name, value] : p) {
    names.push_back(name);
    EXPECT_FALSE(value.empty()) << name;
  }
  EXPECT_THAT(names, ::testing::IsSupersetOf({"rpd", "git", "build_type", "compiler", "host",
                                              "eigen", "yaml-cpp", "spdlog", "fmt"}));
}

TEST(DistributionTest, MeanBoundsAndText) {
  EXPECT_DOUBLE_EQ(Distribution::Uniform(1, 3).Mean(), 2.0);
  EXPECT_DOUBLE_EQ(Distribution::Gaussian(1, 3).Mean(), 1.0);
  // symmetric truncation keeps the mean; a one-sided one moves it to mu + sigma phi(0) / (1/2)
  EXPECT_NEAR(Distribution::TruncatedGaussian(0, 1, -1, 1).Mean(), 0.0, 1e-15);
  EXPECT_NEAR(Distribution::TruncatedGaussian(0, 1, 0, INFINITY).Mean(), std::sqrt(2 / M_PI),
              1e-12);
  EXPECT_EQ(Distribution::TruncatedGaussian(0, 1, -1, 1).ToString(),
            "!TruncatedGaussian {mean: 0, stddev: 1, min: -1, max: 1}");
  EXPECT_THROW(Distribution::Uniform(2, 1), ConfigError);
  EXPECT_THROW(Distribution::Gaussian(0, -1), ConfigError);
  RandomGenerator g(1);
  EXPECT_EQ(Distribution::Constant(4).Sample(g), 4.0);
}

}  // namespace
}  // namespace rpd::core
