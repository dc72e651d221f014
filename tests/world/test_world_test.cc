#include "framework/world/test_world.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/world/relations.h"
#include "framework/world/world_file.h"

namespace rpd::world {
namespace {

const std::string kScenarios = std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/";

std::uint64_t TestSeed() {
  const char* env = std::getenv("RPD_TEST_SEED");
  const std::uint64_t seed = env != nullptr ? std::strtoull(env, nullptr, 10) : 4242;
  std::printf("RPD_TEST_SEED=%llu\n", static_cast<unsigned long long>(seed));
  return seed;
}

// no object collides with another and every movable object rests on a surface
void ExpectPhysical(const World& world) {
  for (const Object& o : world.objects()) {
    if (!o.movable()) continue;
    for (const Object& other : world.objects()) {
      if (other.name == o.name) continue;
      EXPECT_FALSE(CollidesWith(o.shape, o.X_WO, other)) << o.name << " / " << other.name;
    }
    const auto rest = FindRestingPlace(world, o.name, o.X_WO);
    ASSERT_TRUE(rest) << o.name;
    EXPECT_NEAR(rest->X_WO.position.z(), o.X_WO.position.z(), 1e-12) << o.name;
  }
}

int CountType(const World& world, const std::string& type) {
  int n = 0;
  for (const Object& o : world.objects()) n += o.type == type;
  return n;
}

TEST(WorldTestWorldTest, SameGeneratorStateGivesTheSameWorld) {
  const Scenario scenario = LoadScenario(kScenarios + "paper_case.yaml");
  const std::uint64_t seed = TestSeed();
  core::RandomGenerator a(seed);
  core::RandomGenerator b(seed);
  EXPECT_EQ(SaveWorldString(SampleTestWorld(scenario, a)),
            SaveWorldString(SampleTestWorld(scenario, b)));
}

TEST(WorldTestWorldTest, PaperCaseWorldsFollowTheVariationRanges) {
  const Scenario scenario = LoadScenario(kScenarios + "paper_case.yaml");
  core::RandomGenerator rng(TestSeed());
  int shelf10_blocked = 0;
  int shelf9_blocked = 0;
  constexpr int kWorlds = 300;
  for (int i = 0; i < kWorlds; ++i) {
    const World world = SampleTestWorld(scenario, rng);
    ExpectPhysical(world);
    const Eigen::Vector3d p = world.GetObject("cyl1").X_WO.position;
    EXPECT_TRUE(p.x() >= 0.14 && p.x() < 0.225 && p.y() >= 0.225 && p.y() < 0.245) << p.transpose();
    EXPECT_NEAR(p.z(), 0.46, 1e-12);
    // cub1 is either where it starts, in shelf10, or on the tray in its free region
    const Object& cub1 = world.GetObject("cub1");
    if (IsIn(world, "cub1", "shelf10")) {
      ++shelf10_blocked;
      EXPECT_TRUE(cub1.X_WO.position.isApprox(Eigen::Vector3d(-0.072, 0.170, 0.530)));
      EXPECT_FALSE(HasSpace(world, "cylinder", Eigen::Vector3d(-0.070, 0.180, 0.530)));
    } else {
      EXPECT_TRUE(IsOn(world, "cub1", "tray"));
      EXPECT_TRUE(HasSpace(world, "cylinder", Eigen::Vector3d(-0.070, 0.180, 0.530)));
    }
    shelf9_blocked += !HasSpace(world, "cylinder", Eigen::Vector3d(-0.068, 0.240, 0.530));
    EXPECT_LE(CountType(world, "cube"), 2 + 1 + 2);
  }
  // probabilities 0.5 and 0.1: within 5 standard deviations
  EXPECT_NEAR(shelf10_blocked, 0.5 * kWorlds, 5 * std::sqrt(0.25 * kWorlds));
  EXPECT_NEAR(shelf9_blocked, 0.1 * kWorlds, 5 * std::sqrt(0.09 * kWorlds));
}

TEST(WorldTestWorldTest, PalletWorldsVarySlotsAndCubes) {
  const Scenario scenario = LoadScenario(kScenarios + "pallet.yaml");
  core::RandomGenerator rng(TestSeed() + 1);
  int min_slots = 1000, max_slots = 0, min_cubes = 1000, max_cubes = 0;
  for (int i = 0; i < 150; ++i) {
    const World world = SampleTestWorld(scenario, rng);
    ExpectPhysical(world);
    const int slots = static_cast<int>(world.Compartments().size());
    EXPECT_GE(slots, 2);
    EXPECT_LE(slots, 12);
    // every slot lies on the resized pallet's top
    const Object& pal = world.GetObject("pal");
    for (const CompartmentRef& c : world.Compartments()) {
      EXPECT_TRUE(PointOverFootprint(pal.shape, pal.X_WO, c.PlacePose().position, 1e-9))
          << c.compartment->name;
    }
    const int cubes = CountType(world, "cube");
    min_slots = std::min(min_slots, slots);
    max_slots = std::max(max_slots, slots);
    min_cubes = std::min(min_cubes, cubes);
    max_cubes = std::max(max_cubes, cubes);
    EXPECT_GE(cubes, 1);
    EXPECT_LE(cubes, 13);  // 1..12 on the tray, plus maybe one in slot1
  }
  EXPECT_LT(min_slots, max_slots);
  EXPECT_LT(min_cubes, max_cubes);
}

TEST(WorldTestWorldTest, EveryScenarioSamples) {
  for (const char* name : {"sorting", "stacking", "kitting", "clear_table"}) {
    const Scenario scenario = LoadScenario(kScenarios + name + ".yaml");
    core::RandomGenerator rng(TestSeed() + 2);
    for (int i = 0; i < 50; ++i) ExpectPhysical(SampleTestWorld(scenario, rng));
  }
}

// kitting: the wrong part is in the cube slot in about half of the worlds (and on the tray
// otherwise); one to three cubes and cylinders besides it, one or two bars, all on the tray
TEST(WorldTestWorldTest, KittingWorldsSometimesBlockTheCubeSlot) {
  const Scenario scenario = LoadScenario(kScenarios + "kitting.yaml");
  core::RandomGenerator rng(TestSeed() + 3);
  constexpr int kWorlds = 200;
  int blocked = 0;
  for (int i = 0; i < kWorlds; ++i) {
    const World world = SampleTestWorld(scenario, rng);
    ExpectPhysical(world);
    if (IsIn(world, "cylw", "kslot_cube")) {
      ++blocked;
    } else {
      EXPECT_TRUE(IsOn(world, "cylw", "tray"));
    }
    EXPECT_GE(CountType(world, "cube"), 1);
    EXPECT_LE(CountType(world, "cube"), 3);
    EXPECT_GE(CountType(world, "cylinder"), 2);  // cylw and one to three more
    EXPECT_LE(CountType(world, "cylinder"), 4);
    EXPECT_GE(CountType(world, "bar"), 1);
    EXPECT_LE(CountType(world, "bar"), 2);
    for (const char* slot : {"kslot_cyl", "kslot_bar"}) {
      for (const Object& o : world.objects()) {
        if (o.movable()) {
          EXPECT_FALSE(IsIn(world, o.name, slot)) << o.name << " in " << slot;
        }
      }
    }
  }
  EXPECT_NEAR(blocked, 0.5 * kWorlds, 5 * std::sqrt(0.25 * kWorlds));
}

// clear_table: one to six cubes and one to three cylinders, every one on the table
TEST(WorldTestWorldTest, ClearTableWorldsHaveOneToSixCubes) {
  const Scenario scenario = LoadScenario(kScenarios + "clear_table.yaml");
  core::RandomGenerator rng(TestSeed() + 4);
  std::map<int, int> cubes_seen;
  for (int i = 0; i < 200; ++i) {
    const World world = SampleTestWorld(scenario, rng);
    ExpectPhysical(world);
    const int cubes = CountType(world, "cube");
    ++cubes_seen[cubes];
    EXPECT_GE(CountType(world, "cylinder"), 1);
    EXPECT_LE(CountType(world, "cylinder"), 3);
    for (const Object& o : world.objects()) {
      if (o.movable()) {
        EXPECT_TRUE(IsOn(world, o.name, "table")) << o.name;
      }
    }
  }
  for (int n = 1; n <= 6; ++n) EXPECT_GT(cubes_seen[n], 0) << n << " cubes";
  EXPECT_EQ(cubes_seen.begin()->first, 1);
  EXPECT_EQ(cubes_seen.rbegin()->first, 6);
}

// test world i of a world seed: the draw on the stream (seed, "world<i>", "test_world"), named so
TEST(WorldTestWorldTest, DrawTestWorldIsTheSeedsStreamForItsName) {
  const Scenario s = LoadScenario(kScenarios + "paper_case.yaml");
  const std::uint64_t seed = TestSeed();
  EXPECT_EQ(TestWorldName(0), "world0");
  EXPECT_EQ(TestWorldName(12), "world12");
  for (int i = 0; i < 3; ++i) {
    core::RandomGenerator rng = core::DeriveStream(seed, "world" + std::to_string(i), "test_world");
    EXPECT_EQ(SaveWorldString(DrawTestWorld(s, seed, i)), SaveWorldString(SampleTestWorld(s, rng)));
  }
  EXPECT_NE(SaveWorldString(DrawTestWorld(s, seed, 0)), SaveWorldString(DrawTestWorld(s, seed, 1)));
}

TEST(WorldTestWorldTest, ImpossiblePlacementThrows) {
  Scenario scenario = LoadScenario(kScenarios + "paper_case.yaml");
  // a region off the tray: nothing to rest on
  PlacementVariation p;
  p.object = "cub2";
  p.x = core::Distribution::Uniform(1.0, 1.1);
  p.y = core::Distribution::Constant(0.0);
  scenario.config.variations.placements = {p};
  core::RandomGenerator rng(1);
  TestWorldOptions options;
  options.max_draws = 20;
  try {
    SampleTestWorld(scenario, rng, options);
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_STREQ(e.what(), "test world: found no free resting place for 'cub2' in 20 draws");
  }
}

}  // namespace
}  // namespace rpd::world
