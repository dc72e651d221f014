#include "framework/cli/world_labels.h"

#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "tests/core/config_round_trip.h"

namespace rpd::cli {
namespace {

TEST(WorldLabelsTest, ALabelRoundTrips) {
  WorldLabel l;
  l.file = "world_0007.yaml";
  l.feasible = false;
  l.reason = "shelf9: occupied by 'block: 3'";  // needs quoting
  const WorldLabel back = core::LoadYamlString<WorldLabel>(test::ExpectFullRoundTrip(l));
  EXPECT_EQ(back.file, l.file);
  EXPECT_FALSE(back.feasible);
  EXPECT_EQ(back.reason, l.reason);
}

TEST(WorldLabelsTest, TheLabelsFileRoundTrips) {
  WorldLabels labels;
  labels.scenario = "paper_case";
  labels.worlds.push_back({"world_0001.yaml", true, ""});
  labels.worlds.push_back({"world_0002.yaml", false, "no free place for cub1"});
  const std::string text = test::ExpectFullRoundTrip(labels);
  const WorldLabels back = core::LoadYamlString<WorldLabels>(text);
  EXPECT_EQ(back.scenario, "paper_case");
  ASSERT_EQ(back.worlds.size(), 2u);
  EXPECT_EQ(back.worlds[0].file, "world_0001.yaml");
  EXPECT_TRUE(back.worlds[0].feasible);
  EXPECT_EQ(back.worlds[1].file, "world_0002.yaml");
  EXPECT_FALSE(back.worlds[1].feasible);
  EXPECT_EQ(back.worlds[1].reason, "no free place for cub1");
}

TEST(WorldLabelsTest, AWorldWithoutFileIsAnError) {
  try {
    core::LoadYamlString<WorldLabels>("scenario: x\nworlds:\n  - feasible: false\n", "labels.yaml");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "labels.yaml:3:5: worlds[0].file: required key is missing");
  }
}

}  // namespace
}  // namespace rpd::cli
