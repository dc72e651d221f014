// The forward trace's indexed parts against plain computations: the demonstration's effects
// (fused in place with indexes) equal folding Fuse over the groups, and WorldSpaceReach keeps its
// promise for WorldSpaceOverlap (regions further apart never overlap), on every scenario and a
// synthetic demonstration of many groups.

#include "framework/induction/forward_trace.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "framework/core/random.h"
#include "framework/language/text_format.h"

namespace rpd::induction {
namespace {

std::vector<world::Scenario> Scenarios() {
  std::vector<std::string> files;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  std::vector<world::Scenario> out;
  for (const auto& f : files) out.push_back(world::LoadScenario(f));
  // n cubes on a grid of one tray, each moved to its own place on a second grid of it
  const int n = 30, side = 6;
  const double pitch = 0.04, width = side * pitch + 0.04;
  world::Scenario s;
  s.config.name = "synthetic30";
  world::Object tray;
  tray.name = "tray";
  tray.type = "tray";
  tray.role = world::ObjectRole::kSupport;
  tray.shape = world::Shape::Box(2 * width + 0.1, width, 0.01);
  tray.X_WO = world::Pose(Eigen::Vector3d(0.2, 0.0, 0.45));
  s.world.AddObject(tray);
  const Eigen::Vector3d corner(0.2 - width - 0.05 + 0.04, -width / 2 + 0.04, 0.46);
  for (int i = 0; i < n; ++i) {
    world::Object c;
    c.name = fmt::format("c{}", i + 1);
    c.type = "cube";
    c.shape = world::Shape::Box(0.02, 0.02, 0.02);
    c.X_WO = world::Pose(corner + Eigen::Vector3d((i % side) * pitch, (i / side) * pitch, 0));
    s.world.AddObject(c);
    world::ManipulationConfig m;
    m.object = c.name;
    m.to_position = c.X_WO.position + Eigen::Vector3d(width + 0.05, 0, 0);
    s.config.script.push_back(m);
  }
  out.push_back(std::move(s));
  return out;
}

std::string Text(const Effects& e) {
  return fmt::format("pre: {}\nadd: {}\ndel: {}", language::FormatConjunction(e.pre),
                     language::FormatConjunction(e.add), language::FormatConjunction(e.del));
}

TEST(ForwardTraceTest, DemonstrationEqualsTheFoldOfFuseOverTheGroups) {
  for (const world::Scenario& s : Scenarios()) {
    SCOPED_TRACE(s.name());
    const std::vector<trace::DemoBo> bos = GroundTruthFromScenario(s).bos;
    const GroupingResult grouping = FormObjectGroups(bos);
    ASSERT_TRUE(grouping.ok) << grouping.reason;
    const ForwardTrace ft = TraceForward(s.world, bos, grouping.groups);
    ASSERT_TRUE(ft.ok) << ft.reason;
    const SpaceOverlap overlap = WorldSpaceOverlap(s.world);
    Effects folded;
    for (const auto& g : ft.groups) folded = Fuse(folded, g.effects, overlap);
    EXPECT_EQ(Text(ft.demonstration), Text(folded));
  }
}

TEST(ForwardTraceTest, SpaceRegionsFurtherApartThanTheReachNeverOverlap) {
  const char* env = std::getenv("RPD_TEST_SEED");
  const uint64_t seed = env ? std::strtoull(env, nullptr, 10) : 20261212ULL;
  std::printf("RPD_TEST_SEED=%llu\n", static_cast<unsigned long long>(seed));
  for (const world::Scenario& s : Scenarios()) {
    SCOPED_TRACE(s.name());
    const SpaceOverlap overlap = WorldSpaceOverlap(s.world);
    const double reach = WorldSpaceReach(s.world);
    const std::vector<std::string> types = s.world.MovableTypes();
    ASSERT_FALSE(types.empty());
    auto rng = core::DeriveStream(seed, s.name(), "reach");
    int overlapping = 0;
    for (int i = 0; i < 8000; ++i) {
      const std::string& ta =
          types[core::UniformInt(rng, 0, static_cast<int64_t>(types.size()) - 1)];
      const std::string& tb =
          types[core::UniformInt(rng, 0, static_cast<int64_t>(types.size()) - 1)];
      const Eigen::Vector3d pa(core::Uniform(rng, -0.1, 0.1), core::Uniform(rng, -0.1, 0.1),
                               core::Uniform(rng, -0.1, 0.1));
      const Eigen::Vector3d pb =
          pa + Eigen::Vector3d(core::Uniform(rng, -1.2, 1.2), core::Uniform(rng, -1.2, 1.2),
                               core::Uniform(rng, -1.2, 1.2)) *
                   reach;
      if (!overlap(ta, pa, tb, pb)) continue;
      ++overlapping;
      ASSERT_LE((pa - pb).cwiseAbs().maxCoeff(), reach) << ta << " " << tb;
    }
    EXPECT_GT(overlapping, 20);  // the test saw overlaps
  }
}

}  // namespace
}  // namespace rpd::induction
