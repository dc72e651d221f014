// core::IsPlainName and core::JoinUnder: names that are not plain, absolute names, '..' and
// symbolic links leading out of the folder are refused with a message naming the value.

#include <unistd.h>

#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/core/safe_path.h"

namespace rpd::core {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(SafePathTest, PlainNames) {
  for (const char* good : {"paper_case", "a", "A-1.b", "x.yaml", "run-2024_01", "9lives"}) {
    EXPECT_TRUE(IsPlainName(good)) << good;
  }
  for (const char* bad : {"", ".", "..", ".hidden", "../../etc", "a/b", "/etc", "a b", "a\\b",
                          "caf\xc3\xa9", "a\nb", "a:b", "*"}) {
    EXPECT_FALSE(IsPlainName(bad)) << bad;
  }
  EXPECT_TRUE(IsPlainName(std::string(255, 'a')));
  EXPECT_FALSE(IsPlainName(std::string(256, 'a')));
}

class JoinUnderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) / ("rpd_safe_path_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "results");
    fs::create_directories(root_ / "elsewhere");
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string Refusal(const std::string& root, const std::string& relative) {
    try {
      JoinUnder(root, relative, "name");
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "not refused: " << relative;
    return "";
  }
  fs::path root_;
};

TEST_F(JoinUnderTest, JoinsPathsThatStayInside) {
  const std::string results = (root_ / "results").string();
  EXPECT_EQ(JoinUnder(results, "paper_case", "name"), results + "/paper_case");
  EXPECT_EQ(JoinUnder(results, "a/b/c.yaml", "name"), results + "/a/b/c.yaml");
  EXPECT_EQ(JoinUnder(results, "./x", "name"), results + "/./x");
  // the root need not exist yet, nor the path below it
  EXPECT_EQ(JoinUnder(results + "/new", "x/y", "name"), results + "/new/x/y");
  // a relative root (the working folder's results/)
  EXPECT_EQ(JoinUnder("results", "paper_case", "name"), "results/paper_case");
  EXPECT_EQ(JoinUnder("", "paper_case", "name"), "paper_case");
}

TEST_F(JoinUnderTest, RefusesTraversalAndAbsoluteNames) {
  const std::string results = (root_ / "results").string();
  EXPECT_THAT(Refusal(results, "../../etc"),
              HasSubstr("name: '../../etc' has a '..' component; refused, so that nothing is "
                        "written outside " +
                        results));
  EXPECT_THAT(Refusal(results, "a/../../b"), HasSubstr("has a '..' component"));
  EXPECT_THAT(Refusal(results, "a/.."), HasSubstr("has a '..' component"));
  EXPECT_THAT(Refusal(results, "/etc"), HasSubstr("name: '/etc' is an absolute path"));
  EXPECT_THAT(Refusal(results, ""), HasSubstr("name: '' is empty"));
}

TEST_F(JoinUnderTest, RefusesSymbolicLinksLeadingOutside) {
  const std::string results = (root_ / "results").string();
  fs::create_directory_symlink(root_ / "elsewhere", root_ / "results" / "escape");
  EXPECT_THAT(Refusal(results, "escape"),
              HasSubstr("name: 'escape' resolves to " + (root_ / "elsewhere").string() +
                        " through a symbolic link"));
  EXPECT_THAT(Refusal(results, "escape/cells/0.yaml"), HasSubstr("through a symbolic link"));
  // a link to an absolute place outside, dangling or not
  fs::create_directory_symlink("/", root_ / "results" / "to_root");
  EXPECT_THAT(Refusal(results, "to_root/etc"), HasSubstr("through a symbolic link"));
  fs::create_symlink(root_ / "elsewhere" / "missing", root_ / "results" / "dangling");
  EXPECT_THAT(Refusal(results, "dangling"), HasSubstr("through a symbolic link"));
}

TEST_F(JoinUnderTest, AcceptsLinksInsideAndALinkedRoot) {
  const std::string results = (root_ / "results").string();
  fs::create_directories(root_ / "results" / "real");
  fs::create_directory_symlink(root_ / "results" / "real", root_ / "results" / "alias");
  EXPECT_EQ(JoinUnder(results, "alias/x", "name"), results + "/alias/x");
  // the root itself may be a link: what is checked is the path below it
  fs::create_directory_symlink(root_ / "elsewhere", root_ / "linked_root");
  EXPECT_EQ(JoinUnder((root_ / "linked_root").string(), "x", "name"),
            (root_ / "linked_root" / "x").string());
}

}  // namespace
}  // namespace rpd::core
