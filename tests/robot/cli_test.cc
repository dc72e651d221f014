// `rpd robot info URDF`, run as a process (skipped when this build has no rpd executable).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace {

using ::testing::HasSubstr;

struct RpdRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

RpdRun RunRpd(const std::string& args) {
  RpdRun r;
  const std::string cmd = std::string(RPD_BINARY_DIR) + "/framework/cli/rpd " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

bool HaveRpd() {
  return std::filesystem::exists(std::string(RPD_BINARY_DIR) + "/framework/cli/rpd");
}

TEST(RobotCliTest, InfoPrintsThePuma) {
  if (!HaveRpd()) GTEST_SKIP() << "rpd not built in this tree";
  const RpdRun r = RunRpd("robot info " RPD_SOURCE_DIR "/robots/puma260/puma260.urdf");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("chain: base_link -> tcp, 6 joints"));
  EXPECT_THAT(r.output, HasSubstr("tool pose at q = 0: position (0.2032, 0.1270, 0.6119) m"));
  EXPECT_THAT(r.output, HasSubstr("home configuration: (0.8000, 0.5000, -1.8000, 0.0000, 1.3000"));
  EXPECT_THAT(r.output, HasSubstr("estimated reach:"));
}

TEST(RobotCliTest, InfoExitsTwoOnAMalformedFile) {
  if (!HaveRpd()) GTEST_SKIP() << "rpd not built in this tree";
  const RpdRun r = RunRpd("robot info " RPD_SOURCE_DIR "/tests/data/robot/missing_limit.urdf");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("missing_limit.urdf:14:3: joint 'j3': missing <limit>"));
}

}  // namespace
