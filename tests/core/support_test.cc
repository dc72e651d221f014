// Errors, files, logging, progress, provenance and config distributions.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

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

TEST(AtomicFileTest, WriteIfChangedLeavesAnIdenticalFileAlone) {
  namespace fs = std::filesystem;
  const std::string path = testing::TempDir() + "/rpd_if_changed.txt";
  fs::remove(path);
  EXPECT_TRUE(WriteFileIfChanged(path, "one\n"));  // missing: written
  const auto inode = [&path] {
    struct stat st {};
    EXPECT_EQ(::stat(path.c_str(), &st), 0);
    return st.st_ino;
  };
  const auto first = inode();
  EXPECT_FALSE(WriteFileIfChanged(path, "one\n"));  // the same text: untouched
  EXPECT_EQ(inode(), first);
  EXPECT_TRUE(WriteFileIfChanged(path, "two\n"));  // same size, other text: replaced
  EXPECT_EQ(ReadFile(path), "two\n");
  EXPECT_NE(inode(), first);
  EXPECT_TRUE(WriteFileIfChanged(path, "three\n"));  // other size
  EXPECT_EQ(ReadFile(path), "three\n");
  EXPECT_TRUE(WriteFileIfChanged(path, ""));  // empty
  EXPECT_EQ(ReadFile(path), "");
  EXPECT_FALSE(WriteFileIfChanged(path, ""));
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

// Runs `body` with stderr (fd 2) redirected to `fd`, then restores it.
template <typename Body>
void WithStderrOn(int fd, Body body) {
  std::fflush(stderr);
  const int saved = dup(2);
  ASSERT_GE(saved, 0);
  ASSERT_GE(dup2(fd, 2), 0);
  body();
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
}

TEST(ProgressTest, ChoosesSilenceOnItsOwnWhenStderrIsAFile) {
  // the constructor without `enabled` detects the terminal itself
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  bool enabled = true;
  WithStderrOn(fileno(file), [&] {
    Progress p(4, "auto");
    enabled = p.enabled();
    p.Advance(2);
    p.Advance(2);
    p.Finish();
  });
  EXPECT_FALSE(enabled);
  EXPECT_EQ(std::ftell(file), 0);
  std::fseek(file, 0, SEEK_END);
  EXPECT_EQ(std::ftell(file), 0) << "nothing may be printed on a non-terminal";
  std::fclose(file);

  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  WithStderrOn(fds[1], [&] {
    Progress p(3, "piped");
    enabled = p.enabled();
    p.Advance(3);
  });
  close(fds[1]);
  char buffer[64];
  EXPECT_FALSE(enabled);
  EXPECT_EQ(read(fds[0], buffer, sizeof buffer), 0) << "a pipe gets nothing either";
  close(fds[0]);
}

TEST(ProgressTest, DrawsOnItsOwnWhenStderrIsATerminal) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0) {
    GTEST_SKIP() << "no pseudo-terminal available";
  }
  const int terminal = open(ptsname(master), O_RDWR | O_NOCTTY);
  ASSERT_GE(terminal, 0);
  bool enabled = false;
  WithStderrOn(terminal, [&] {
    Progress p(2, "tty");
    enabled = p.enabled();
    p.Advance(2);
  });
  close(terminal);
  EXPECT_TRUE(enabled);
  std::string seen;
  fcntl(master, F_SETFL, O_NONBLOCK);
  char buffer[256];
  for (ssize_t n; (n = read(master, buffer, sizeof buffer)) > 0;) seen.append(buffer, n);
  close(master);
  EXPECT_NE(seen.find("tty [#"), std::string::npos) << seen;
  EXPECT_NE(seen.find("2/2 100%"), std::string::npos) << seen;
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
