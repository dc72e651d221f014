// Issue 16: every place a scenario's variations draw a part at lies within the PUMA 260's reach
// with the tool pointing down, from the grasp height up to the transfer heights the plans use, so
// a world labelled feasible is not one the arm cannot serve. The regions are boxes at a fixed z;
// at a given height the arm's reach is a ball around the shoulder, and the point of a box farthest
// from any point is one of its corners, so the corners of each region (and midpoints of its
// edges, for the inner limit) are checked.

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "framework/language/translator.h"
#include "framework/robot/inverse_kinematics.h"
#include "framework/robot/robot_model.h"
#include "framework/world/scenario.h"

namespace rpd::execution {
namespace {

const robot::RobotModel& Puma() {
  static const robot::RobotModel m =
      robot::LoadRobotModel(std::string(RPD_SOURCE_DIR) + "/robots/puma260/puma260.urdf");
  return m;
}

// "" when the tool-down pose at (x, y, z) is solvable, else the solver's reason
std::string Unreachable(double x, double y, double z) {
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.linear() = language::ToolDownOrientation().toRotationMatrix();
  X_WT.translation() = Eigen::Vector3d(x, y, z);
  const robot::IkResult r = robot::SolveIk(Puma(), X_WT, Puma().home);
  return r.ok() ? "" : r.reason;
}

struct Region {
  std::string what;
  double x0, x1, y0, y1, z;
};

std::vector<Region> PartRegions(const world::Scenario& s) {
  std::vector<Region> out;
  const auto& v = s.variations();
  for (const auto& c : v.counts) {
    out.push_back({"counts " + c.template_object, c.region.x.Min(), c.region.x.Max(),
                   c.region.y.Min(), c.region.y.Max(), c.region.z.Min()});
  }
  for (const auto& p : v.placements) {
    const double z = p.z ? p.z->Min() : s.world.GetObject(p.object).X_WO.position.z();
    out.push_back({"placements " + p.object, p.x.Min(), p.x.Max(), p.y.Min(), p.y.Max(), z});
  }
  for (const auto& c : v.compartments) {
    if (!c.free_region) continue;
    const auto& r = *c.free_region;
    out.push_back({"compartments " + c.compartment + " free_region", r.x.Min(), r.x.Max(),
                   r.y.Min(), r.y.Max(), r.z.Min()});
  }
  return out;
}

// the part regions of the scenarios whose comments promise that the PUMA reaches them
TEST(ScenarioReachTest, PartRegionsLieWithinThePumasReach) {
  for (const char* name : {"sorting", "kitting"}) {
    const world::Scenario s =
        world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/" + name + ".yaml");
    for (const Region& r : PartRegions(s)) {
      for (double x : {r.x0, 0.5 * (r.x0 + r.x1), r.x1}) {
        for (double y : {r.y0, 0.5 * (r.y0 + r.y1), r.y1}) {
          // grasp (a 4 cm part's middle) up to 5 cm above its base (transfer heights; near the edge
          // of the reach the demonstrator travels lower)
          for (double dz : {0.01, 0.02, 0.03, 0.04, 0.05}) {
            const std::string why = Unreachable(x, y, r.z + dz);
            EXPECT_EQ(why, "") << fmt::format("{} {}: ({:.3f}, {:.3f}, {:.3f})", name, r.what, x, y,
                                              r.z + dz);
          }
        }
      }
    }
  }
}

// the check itself: the far corner sorting's tray region had before (0.31, 0.28) is out of reach
TEST(ScenarioReachTest, TheTraysFarCornerIsOutOfReach) {
  EXPECT_NE(Unreachable(0.31, 0.28, 0.53), "");
  EXPECT_NE(Unreachable(0.27, 0.27, 0.53), "");
  EXPECT_EQ(Unreachable(0.20, 0.15, 0.53), "");
}

}  // namespace
}  // namespace rpd::execution
