// The tool's yaw follows the part (issue 16): the grasp yaw modulo a shape's symmetry and within
// the wrist's reach, a turned part picked and placed on the world model and on the simulated PUMA,
// and GoalFeasible counting what a goal's variables need in hand-made worlds.

#include <cmath>
#include <numbers>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/yaml_archive.h"
#include "framework/dialog/session.h"
#include "framework/execution/execution.h"
#include "framework/execution/instantiation.h"
#include "framework/induction/knowledge_base.h"
#include "framework/language/text_format.h"
#include "framework/world/world_file.h"
#include "oracles/perfect_oracle.h"

namespace rpd::execution {
namespace {

using internal::ChooseGroupYaws;
using internal::DemoYaws;
using internal::EquivalentYaws;
using internal::GroupYaws;
using internal::YawPeriod;
constexpr double kPi = std::numbers::pi;

// the angle between a and b modulo `period` (period 0: 0), in [0, period / 2]
double ModDistance(double a, double b, double period) {
  if (period <= 0.0) return 0.0;
  const double r = std::fmod(std::abs(a - b), period);
  return std::min(r, period - r);
}

double AngularDistance(double a, double b) { return ModDistance(a, b, 2 * kPi); }

world::Object Part(const world::Shape& shape, double yaw) {
  world::Object o;
  o.name = "p";
  o.type = "part";
  o.shape = shape;
  o.X_WO = world::Pose::FromYaw(Eigen::Vector3d(0.2, 0.1, 0.46), yaw);
  return o;
}

TEST(GraspYawTest, PeriodFollowsTheFootprint) {
  EXPECT_DOUBLE_EQ(YawPeriod(world::Shape::Box(0.04, 0.016, 0.016)), kPi);
  EXPECT_DOUBLE_EQ(YawPeriod(world::Shape::Box(0.02, 0.02, 0.03)), kPi / 2);
  EXPECT_DOUBLE_EQ(YawPeriod(world::Shape::Cylinder(0.009, 0.04)), 0.0);
}

TEST(GraspYawTest, EquivalentYawsAreSortedByDistanceFromTheToolYaw) {
  // a bar at 0.3 rad, the tool at pi: 0.3 - pi is 0.3 from pi (wrapped), 0.3 is 2.84 from it
  const std::vector<double> bar = EquivalentYaws(0.3, kPi, kPi);
  ASSERT_EQ(bar.size(), 2u);
  EXPECT_NEAR(bar[0], 0.3 - kPi, 1e-12);
  EXPECT_NEAR(bar[1], 0.3, 1e-12);
  // a square footprint: four, every one equivalent and in (-pi, pi]
  const std::vector<double> cube = EquivalentYaws(0.1, kPi / 2, 0.0);
  ASSERT_EQ(cube.size(), 4u);
  EXPECT_NEAR(cube[0], 0.1, 1e-12);
  for (size_t i = 0; i < cube.size(); ++i) {
    EXPECT_GT(cube[i], -kPi);
    EXPECT_LE(cube[i], kPi);
    EXPECT_NEAR(ModDistance(cube[i], 0.1, kPi / 2), 0.0, 1e-12);
    if (i > 0) {
      EXPECT_LE(AngularDistance(cube[i - 1], 0.0), AngularDistance(cube[i], 0.0) + 1e-12);
    }
  }
  // a cylinder: any yaw, the tool's own first
  const std::vector<double> cyl = EquivalentYaws(1.0, 0.0, -0.5);
  EXPECT_NEAR(cyl[0], -0.5, 1e-12);
  EXPECT_EQ(cyl.size(), 8u);
}

TEST(GraspYawTest, GripTurnsWithThePartAndReleasePlacesAsDemonstrated) {
  const world::Shape bar = world::Shape::Box(0.04, 0.016, 0.016);
  DemoYaws demo;
  demo.tool_grip = 0.2;  // demonstrated: the tool turned 0.2 rad against the part
  demo.part_pick = 0.0;
  demo.part_place = 0.1;
  demo.tool_release = 0.3;
  for (double part_yaw : {-0.5, -0.2, 0.0, 0.35, 0.5, 2.9}) {
    const world::Object p = Part(bar, part_yaw);
    const GroupYaws y = ChooseGroupYaws(p, demo, kPi, {}, {});
    // independent check: the tool stands to the part as demonstrated, modulo the footprint
    EXPECT_NEAR(ModDistance(y.grip - part_yaw, demo.tool_grip - demo.part_pick, kPi), 0.0, 1e-9)
        << part_yaw;
    // the nearest such yaw to the tool's yaw now (pi): within a half period of it
    EXPECT_LE(AngularDistance(y.grip, kPi), kPi / 2 + 1e-9) << part_yaw;
    // placed at the demonstrated place yaw modulo pi, after the tool turned by the least
    EXPECT_NEAR(ModDistance(y.placed, demo.part_place, kPi), 0.0, 1e-9) << part_yaw;
    EXPECT_NEAR(AngularDistance(y.placed, part_yaw + y.release - y.grip), 0.0, 1e-9);
    EXPECT_LE(AngularDistance(y.release, y.grip), kPi / 2 + 1e-9) << part_yaw;
    EXPECT_LE(std::abs(y.pick_turn), kPi / 2 + 1e-12);
  }
  // the wrist cannot reach the nearest grasp: the other equivalent one is taken
  const world::Object p = Part(bar, 0.4);
  const GroupYaws near = ChooseGroupYaws(p, demo, kPi, {}, {});
  const GroupYaws other = ChooseGroupYaws(
      p, demo, kPi, [&](double yaw) { return AngularDistance(yaw, near.grip) > 1e-6; }, {});
  EXPECT_NEAR(AngularDistance(other.grip, near.grip), kPi, 1e-9);
  // none reachable: the nearest (the backend then reports ik_unreachable)
  const GroupYaws none = ChooseGroupYaws(p, demo, kPi, [](double) { return false; }, {});
  EXPECT_NEAR(none.grip, near.grip, 1e-12);
  // a cube: a quarter turn is the same footprint
  const GroupYaws cube =
      ChooseGroupYaws(Part(world::Shape::Box(0.02, 0.02, 0.02), 1.2), DemoYaws{}, kPi, {}, {});
  EXPECT_NEAR(ModDistance(cube.grip, 1.2, kPi / 2), 0.0, 1e-9);
  EXPECT_LE(AngularDistance(cube.grip, kPi), kPi / 4 + 1e-9);
  // a cylinder: gripped and released at the tool's yaw now
  const GroupYaws cyl =
      ChooseGroupYaws(Part(world::Shape::Cylinder(0.009, 0.04), 0.7), demo, 2.0, {}, {});
  EXPECT_NEAR(cyl.grip, 2.0, 1e-12);
  EXPECT_NEAR(cyl.release, 2.0, 1e-12);
}

world::Scenario Scenario(const std::string& name) {
  return world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/" + name + ".yaml");
}

const robot::RobotModel& Puma() {
  static const robot::RobotModel m =
      robot::LoadRobotModel(std::string(RPD_SOURCE_DIR) + "/robots/puma260/puma260.urdf");
  return m;
}

// `w` with object `name` turned to `yaw` (and moved to p when given)
world::World Turned(const world::World& w, const std::string& name, double yaw) {
  world::WorldConfig c = world::DescribeWorld(w);
  for (auto& o : c.objects) {
    if (o.name != name) continue;
    o.orientation.reset();
    o.yaw = yaw;
  }
  return world::LoadWorldString(core::SaveYamlString(c), "turned.yaml");
}

struct Kitting {
  world::Scenario s = Scenario("kitting");
  ExecutablePlan plan;
  language::Condition goal;
  Kitting() {
    oracles::PerfectOracle perfect(s, {});
    dialog::Session session(perfect);
    induction::InductionResult r =
        induction::Induce(s.world, induction::GroundTruthFromScenario(s), session);
    EXPECT_TRUE(r.ok) << r.reason;
    plan = FromStored(induction::MakeStoredPlan(r.plan, s.world, "kitting", s.name()));
    goal = TaskGoal(s);
  }
};
const Kitting& Kit() {
  static const Kitting k;
  return k;
}

// The kit's bar slot is 46 x 22 mm for a 40 x 16 mm bar: turned by 0.45 rad (its footprint then
// 43.6 x 31.9 mm) it fits only when the tool turns it back. Picked turned, placed as demonstrated,
// on the world model (IK with the turned tool) and on the simulated PUMA (the VAL II program's T).
TEST(GraspYawTest, ATurnedBarIsPickedAndPlacedAsDemonstrated) {
  const Kitting& k = Kit();
  const induction::KnowledgeGroup* bar = nullptr;
  for (const auto& g : k.plan.entry.groups) {
    if (g.type == "bar") bar = &g;
  }
  ASSERT_NE(bar, nullptr);
  for (double yaw : {0.45, -0.45}) {
    const world::World w = Turned(k.s.world, "bar1", yaw);
    for (bool simulate : {false, true}) {
      ExecutionOptions o;
      o.robot = &Puma();
      o.simulate = simulate;
      o.seed = 3;
      const ExecutionOutcome r = ExecutePlanInWorld(k.plan, w, k.goal, o);
      ASSERT_EQ(r.outcome, OutcomeClass::kSucceeded)
          << "yaw " << yaw << (simulate ? " simulated: " : " symbolic: ") << r.reason;
      const world::Object& placed = r.final_world.GetObject("bar1");
      EXPECT_NEAR(ModDistance(world::YawOf(placed.X_WO), bar->place_yaw, kPi), 0.0, 0.01)
          << "yaw " << yaw << (simulate ? " simulated" : " symbolic");
      EXPECT_TRUE(world::IsIn(r.final_world, "bar1", "kslot_bar"));
      if (simulate) {
        // the program turns the tool: some location's T is neither 0 nor 180 degrees
        EXPECT_THAT(r.valii, ::testing::Not(::testing::IsEmpty()));
        bool turned = false;
        std::istringstream in(r.valii);
        for (std::string line; std::getline(in, line);) {
          const auto at = line.find("TRANS(");
          if (at == std::string::npos) continue;
          const double t = std::stod(line.substr(line.rfind(',') + 1));
          turned = turned || ModDistance(t, 0.0, 180.0) > 1.0;
        }
        EXPECT_TRUE(turned) << r.valii;
      }
    }
  }
  // the demonstration's own world: unturned parts keep the default tool orientation (T = 0)
  ExecutionOptions o;
  o.robot = &Puma();
  const ExecutionOutcome r = ExecutePlanInWorld(k.plan, k.s.world, k.goal, o);
  EXPECT_EQ(r.outcome, OutcomeClass::kSucceeded) << r.reason;
  for (const auto& bo : r.sequenced.program) {
    if (bo.is_motion()) {
      EXPECT_FALSE(bo.destination.frame().q_WT.has_value());
    }
  }
}

// ---- GoalFeasible counts what the goal's variables need

world::World Without(const world::World& w, const std::vector<std::string>& names) {
  world::WorldConfig c = world::DescribeWorld(w);
  std::vector<world::ObjectConfig> keep;
  for (const auto& o : c.objects) {
    if (std::find(names.begin(), names.end(), o.name) == names.end()) keep.push_back(o);
  }
  c.objects = keep;
  return world::LoadWorldString(core::SaveYamlString(c), "without.yaml");
}

TEST(GoalFeasibleTest, ClearTableNeedsThreeCubes) {
  const world::Scenario s = Scenario("clear_table");
  const language::Condition goal = TaskGoal(s);  // in(?cub1,bin) ^ type(?cub1,cube) ^ ...
  std::string why;
  EXPECT_TRUE(GoalFeasible(s.world, goal, {}, {}, &why)) << why;
  EXPECT_FALSE(GoalFeasible(Without(s.world, {"cub3"}), goal, {}, {}, &why));
  EXPECT_EQ(why, "3 cube object(s) needed, 2 present");
  EXPECT_FALSE(GoalFeasible(Without(s.world, {"cub2", "cub3"}), goal, {}, {}, &why));
  EXPECT_EQ(why, "3 cube object(s) needed, 1 present");
  // the cylinders do not stand in for cubes
  EXPECT_FALSE(GoalFeasible(Without(s.world, {"cub1", "cub2", "cub3"}), goal, {}, {}, &why));
  EXPECT_EQ(why, "3 cube object(s) needed, 0 present");
}

TEST(GoalFeasibleTest, SortingNeedsTwoOfEachType) {
  const world::Scenario s = Scenario("sorting");
  const language::Condition goal = TaskGoal(s);
  std::string why;
  EXPECT_TRUE(GoalFeasible(s.world, goal, {}, {}, &why)) << why;
  EXPECT_FALSE(GoalFeasible(Without(s.world, {"cyl2"}), goal, {}, {}, &why));
  EXPECT_EQ(why, "2 cylinder object(s) needed, 1 present");
  EXPECT_FALSE(GoalFeasible(Without(s.world, {"cub1"}), goal, {}, {}, &why));
  EXPECT_EQ(why, "2 cube object(s) needed, 1 present");
}

TEST(GoalFeasibleTest, KittingAndStackingCountTheirVariables) {
  const world::Scenario kit = Scenario("kitting");
  std::string why;
  EXPECT_TRUE(GoalFeasible(kit.world, TaskGoal(kit), {"cylw"}, {}, &why)) << why;
  EXPECT_FALSE(GoalFeasible(Without(kit.world, {"bar1"}), TaskGoal(kit), {"cylw"}, {}, &why));
  EXPECT_EQ(why, "1 bar object(s) needed, 0 present");
  // stacking: on(?b2,?b1) makes ?b1 an object variable too: three distinct blocks
  const world::Scenario st = Scenario("stacking");
  const language::Condition tower = TaskGoal(st);
  EXPECT_TRUE(GoalFeasible(st.world, tower, {}, {}, &why)) << why;
  EXPECT_FALSE(GoalFeasible(Without(st.world, {"b3"}), tower, {}, {}, &why));
  EXPECT_EQ(why, "3 block object(s) needed, 2 present");
  // untyped variables take any movable objects, distinct ones: a tower of three needs three
  const language::Condition untyped = language::ParseCondition("on(?x,?y) ^ on(?y,?z)");
  EXPECT_TRUE(GoalFeasible(st.world, untyped, {}, {}, &why)) << why;
  EXPECT_FALSE(GoalFeasible(Without(st.world, {"b2", "b3"}), untyped, {}, {}, &why));
  EXPECT_THAT(why, ::testing::HasSubstr("3 movable object(s) needed"));
  // a constant container or support the world lacks
  EXPECT_FALSE(GoalFeasible(st.world, language::ParseCondition("in(?x,nowhere)"), {}, {}, &why));
  EXPECT_EQ(why, "no compartment nowhere");
  EXPECT_FALSE(GoalFeasible(st.world, language::ParseCondition("on(?x,nothing)"), {}, {}, &why));
  EXPECT_EQ(why, "no support nothing");
}

TEST(GoalFeasibleTest, AVariableObjectsPlaceMustBeFree) {
  const world::Scenario st = Scenario("stacking");
  const language::Condition goal =
      language::ParseCondition("position(?b,(200 200 460)) ^ type(?b,block)");
  std::string why;
  EXPECT_TRUE(GoalFeasible(st.world, goal, {}, {}, &why)) << why;
  // a cylinder standing there (not a block, not a movable blocker) blocks it
  world::WorldConfig c = world::DescribeWorld(st.world);
  world::ObjectConfig cyl;
  cyl.name = "cylx";
  cyl.type = "cylinder";
  cyl.cylinder = world::CylinderConfig{0.009, 0.04};
  cyl.position = Eigen::Vector3d(0.2, 0.2, 0.46);
  c.objects.push_back(cyl);
  const world::World blocked = world::LoadWorldString(core::SaveYamlString(c), "blocked.yaml");
  EXPECT_FALSE(GoalFeasible(blocked, goal, {}, {}, &why));
  EXPECT_THAT(why, ::testing::HasSubstr("is not free for ?b"));
  EXPECT_TRUE(GoalFeasible(blocked, goal, {"cylx"}, {}, &why)) << why;
}

}  // namespace
}  // namespace rpd::execution
