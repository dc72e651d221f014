// Labelled test worlds (framework/execution/test_worlds.h): the one draw of a world seed, the
// labels file and the folder of worlds.

#include "framework/execution/test_worlds.h"

#include <unistd.h>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/world/test_world.h"
#include "framework/world/world_file.h"
#include "tests/core/config_round_trip.h"

namespace rpd::execution {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

world::Scenario Scenario(const std::string& name) {
  return world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/" + name + ".yaml");
}

std::string TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("rpd_test_worlds_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir.string();
}

TEST(WorldLabelsTest, ALabelRoundTrips) {
  WorldLabel l;
  l.file = "world7.yaml";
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
  labels.seed = 18446744073709551615ull;  // the largest world seed survives the round trip
  labels.worlds.push_back({"world0.yaml", true, ""});
  labels.worlds.push_back({"world1.yaml", false, "no free place for cub1"});
  const std::string text = test::ExpectFullRoundTrip(labels);
  const WorldLabels back = core::LoadYamlString<WorldLabels>(text);
  EXPECT_EQ(back.scenario, "paper_case");
  EXPECT_EQ(back.seed, labels.seed);
  ASSERT_EQ(back.worlds.size(), 2u);
  EXPECT_EQ(back.worlds[0].file, "world0.yaml");
  EXPECT_TRUE(back.worlds[0].feasible);
  EXPECT_EQ(back.worlds[1].file, "world1.yaml");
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

// world i of a seed is world::DrawTestWorld(scenario, seed, i), named world<i>, labelled by
// GoalFeasible with the scenario's enabling objects as movable blockers; the same seed draws the
// same worlds, and a prefix of a longer draw is the shorter draw
TEST(DrawTestWorldsTest, WorldsOfASeedAreTheOneDrawLabelled) {
  const world::Scenario s = Scenario("paper_case");
  ASSERT_EQ(s.EnablingObjects(), std::vector<std::string>{"cub1"});
  const language::Condition goal = TaskGoal(s);
  const std::vector<LabelledWorld> ten = DrawTestWorlds(s, goal, 10, 42);
  const std::vector<LabelledWorld> three = DrawTestWorlds(s, goal, 3, 42);
  ASSERT_EQ(ten.size(), 10u);
  int feasible = 0;
  for (int i = 0; i < 10; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(ten[i].name, "world" + std::to_string(i));
    const world::World w = world::DrawTestWorld(s, 42, i);
    EXPECT_EQ(world::SaveWorldString(ten[i].world), world::SaveWorldString(w));
    std::string why;
    ASSERT_TRUE(ten[i].feasible.has_value());
    EXPECT_EQ(*ten[i].feasible, GoalFeasible(w, goal, {"cub1"}, {}, &why));
    EXPECT_EQ(ten[i].reason, *ten[i].feasible ? "" : why);
    feasible += *ten[i].feasible ? 1 : 0;
    if (i < 3) {
      EXPECT_EQ(world::SaveWorldString(three[i].world), world::SaveWorldString(w));
    }
  }
  EXPECT_GT(feasible, 0);
  EXPECT_NE(world::SaveWorldString(DrawTestWorlds(s, goal, 1, 43)[0].world),
            world::SaveWorldString(ten[0].world));
}

TEST(DrawTestWorldsTest, AFolderOfWorldsRoundTrips) {
  const world::Scenario s = Scenario("paper_case");
  const std::vector<LabelledWorld> worlds = DrawTestWorlds(s, TaskGoal(s), 4, 7);
  const std::string dir = TempDir("round_trip");
  SaveLabelledWorlds(worlds, s.name(), 7, dir);
  const WorldLabels labels = core::LoadYamlFile<WorldLabels>(dir + "/labels.yaml");
  EXPECT_EQ(labels.scenario, "paper_case");
  EXPECT_EQ(labels.seed, 7u);
  ASSERT_EQ(labels.worlds.size(), 4u);
  EXPECT_EQ(labels.worlds[3].file, "world3.yaml");
  // a world file nobody labelled is read too, after the labelled ones
  core::WriteFileAtomically(dir + "/extra.yaml", world::SaveWorldString(s.world));
  const std::vector<LabelledWorld> back = LoadLabelledWorlds(dir);
  ASSERT_EQ(back.size(), 5u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(back[i].name, worlds[i].name);
    EXPECT_EQ(back[i].feasible, worlds[i].feasible);
    EXPECT_EQ(back[i].reason, worlds[i].reason);
    EXPECT_EQ(world::SaveWorldString(back[i].world), world::SaveWorldString(worlds[i].world));
  }
  EXPECT_EQ(back[4].name, "extra");
  EXPECT_FALSE(back[4].feasible.has_value());
  // a labelled file that is missing is an error naming both
  fs::remove(dir + "/world2.yaml");
  try {
    LoadLabelledWorlds(dir);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("labels.yaml: lists world2.yaml, which is not in"));
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rpd::execution
