#include <chrono>
#include <cmath>
#include <cstdio>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/core/yaml_archive.h"
#include "framework/robot/inverse_kinematics.h"
#include "framework/robot/robot_model.h"
#include "framework/robot/simulated_robot.h"
#include "tests/robot/test_support.h"

namespace rpd::robot {
namespace {

using testing::Arm4Urdf;
using ::testing::HasSubstr;
using testing::PumaUrdf;
using testing::RandomConfiguration;
using testing::TestSeed;

const RobotModel& Puma() {
  static const RobotModel m = LoadRobotModel(PumaUrdf());
  return m;
}
const RobotModel& Arm4() {
  static const RobotModel m = LoadRobotModel(Arm4Urdf());
  return m;
}

// a tool-down pose at p (metres), tool x along world x
Eigen::Isometry3d ToolDown(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X.translation() = p;
  return X;
}

// the configuration reaching X nearest a typical elbow-up posture
Eigen::VectorXd PumaConfiguration(const Eigen::Isometry3d& X) {
  Eigen::VectorXd seed(6);
  seed << 0.8, 0.5, -1.8, 0.0, 1.3, 0.0;
  const IkResult r = SolveIk(Puma(), X, seed);
  EXPECT_TRUE(r.ok()) << r.reason;
  return r.q;
}

TEST(RobotSimulatedRobotTest, SimbodyToolPoseEqualsForwardKinematics) {
  core::RandomGenerator rng(TestSeed(31));
  for (const RobotModel* m : {&Puma(), &Arm4()}) {
    auto robot = SimulatedRobot::Create(*m);
    const int n = m->chain.num_joints();
    double worst_p = 0.0, worst_r = 0.0;
    for (int trial = 0; trial < 1000; ++trial) {
      const Eigen::VectorXd q = RandomConfiguration(m->chain, rng);
      robot->SetState(q, Eigen::VectorXd::Zero(n));
      const Eigen::Isometry3d a = robot->SimbodyToolPose(), b = m->chain.CalcToolPose(q);
      worst_p = std::max(worst_p, (a.translation() - b.translation()).norm());
      worst_r = std::max(worst_r, RotationError(a.linear(), b.linear()).norm());
    }
    std::printf("%s: worst tool position difference %.3g m, rotation %.3g rad\n", m->name.c_str(),
                worst_p, worst_r);
    EXPECT_LT(worst_p, 1e-9);
    EXPECT_LT(worst_r, 1e-9);
  }
}

TEST(RobotSimulatedRobotTest, InertiasMatchSimbodyKineticEnergy) {
  // ½ M_ii for a unit speed of joint i alone: checks mass, centre of mass and inertia frames
  core::RandomGenerator rng(TestSeed(32));
  for (const RobotModel* m : {&Puma(), &Arm4()}) {
    auto robot = SimulatedRobot::Create(*m);
    const int n = m->chain.num_joints();
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q = RandomConfiguration(m->chain, rng);
      const Eigen::VectorXd d = m->chain.CalcMassMatrixDiagonal(q);
      for (int i = 0; i < n; ++i) {
        robot->SetState(q, Eigen::VectorXd::Unit(n, i));
        EXPECT_NEAR(robot->KineticEnergy(), 0.5 * d[i], 1e-12 + 1e-10 * d[i])
            << m->name << " " << i;
      }
    }
  }
}

// (a check of the model, so with an error-controlled integrator; ExponentialEuler is first order:
// RobotSimulatedRobotTest.ExponentialEuler* below)
TEST(RobotSimulatedRobotTest, FreeArmConservesEnergy) {
  SimulationConfig config;
  config.integrator = "RungeKuttaMerson";
  config.servo = false;
  config.joint_stops = false;
  config.joint_damping = false;
  config.accuracy = 1e-10;
  for (const RobotModel* m : {&Puma(), &Arm4()}) {
    const int n = m->chain.num_joints();
    Eigen::VectorXd q0 = m->chain.Clamp(Eigen::VectorXd::Constant(n, 0.3));
    auto robot = SimulatedRobot::Create(*m, config, q0);
    Eigen::VectorXd v0 = Eigen::VectorXd::LinSpaced(n, 1.0, -0.5);
    if (n == 4) v0[1] = 0.05;  // the lift stays inside its travel (no stops here)
    robot->SetState(q0, v0);
    const double e0 = robot->TotalEnergy();
    double ke_scale = robot->KineticEnergy(), drift = 0.0;
    for (int k = 0; k < 200; ++k) {
      ASSERT_TRUE(robot->Advance(0.01).ok()) << robot->failure();
      drift = std::max(drift, std::abs(robot->TotalEnergy() - e0));
      ke_scale = std::max(ke_scale, robot->KineticEnergy());
    }
    std::printf("%s: energy drift over 2 s %.3g J, kinetic-energy scale %.3g J, ratio %.3g\n",
                m->name.c_str(), drift, ke_scale, drift / ke_scale);
    EXPECT_NEAR(robot->time(), 2.0, 1e-12);
    EXPECT_LT(drift, 1e-6 * ke_scale);
  }
}

TEST(RobotSimulatedRobotTest, ServoHoldsAgainstGravity) {
  const Eigen::VectorXd q0 = PumaConfiguration(ToolDown({0.22, 0.22, 0.45}));
  auto robot = SimulatedRobot::Create(Puma(), {}, q0);
  ASSERT_TRUE(robot->Advance(1.0).ok());
  EXPECT_LT((robot->q() - q0).norm(), 1e-6);
}

TEST(RobotSimulatedRobotTest, ResolvedRateFollowsAConstantVelocity) {
  const Eigen::Isometry3d X0 = ToolDown({0.17, 0.22, 0.45});
  auto robot = SimulatedRobot::Create(Puma(), {}, PumaConfiguration(X0));
  Eigen::Matrix<double, 6, 1> V = Eigen::Matrix<double, 6, 1>::Zero();
  V[3] = 0.1;  // 0.1 m/s along world x
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    const TeleopReport rep = robot->StepTeleop(V, 0.01);
    ASSERT_EQ(rep.status, MotionStatus::kOk) << rep.reason;
    EXPECT_FALSE(rep.limited);
    worst = std::max(worst, rep.position_error);
  }
  const Eigen::Vector3d moved = robot->ToolPose().translation() - X0.translation();
  std::printf("resolved rate at 0.1 m/s: worst tracking error %.3g m, moved (%.4f, %.4f, %.4f) m\n",
              worst, moved.x(), moved.y(), moved.z());
  EXPECT_LT(worst, 2e-3);
  EXPECT_NEAR(moved.x(), 0.1, 3e-3);
  EXPECT_NEAR(moved.y(), 0.0, 1e-3);
  EXPECT_NEAR(moved.z(), 0.0, 1e-3);
  EXPECT_NEAR(robot->time(), 1.0, 1e-9);
  // the tool keeps pointing down
  EXPECT_LT(RotationError(robot->ToolPose().linear(), X0.linear()).norm(), 2e-3);
}

TEST(RobotSimulatedRobotTest, StraightLineMoveEndsAtItsTarget) {
  auto robot =
      SimulatedRobot::Create(Puma(), {}, PumaConfiguration(ToolDown({0.22, 0.092, 0.428})));
  const Eigen::Isometry3d target = ToolDown({0.22, 0.223, 0.452});
  const MotionResult r = robot->MoveLinear(target);
  ASSERT_TRUE(r.ok()) << r.reason;
  std::printf("MOVES: %.3g s, final error %.3g m\n", r.duration, r.position_error);
  EXPECT_LT((robot->ToolPose().translation() - target.translation()).norm(), 0.5e-3);
  EXPECT_LT(r.rotation_error, 1e-2);
}

TEST(RobotSimulatedRobotTest, StraightLineStaysOnTheLine) {
  const Eigen::Isometry3d start = ToolDown({0.22, 0.10, 0.45});
  auto robot = SimulatedRobot::Create(Puma(), {}, PumaConfiguration(start));
  MotionLimits limits;
  limits.linear_speed = 0.1;
  // move in 2 cm pieces and check the tool stays on the line between them
  for (int k = 1; k <= 5; ++k) {
    const MotionResult r = robot->MoveLinear(ToolDown({0.22, 0.10 + 0.02 * k, 0.45}), limits);
    ASSERT_TRUE(r.ok()) << r.reason;
    const Eigen::Vector3d p = robot->ToolPose().translation();
    EXPECT_NEAR(p.x(), 0.22, 0.5e-3);
    EXPECT_NEAR(p.z(), 0.45, 0.5e-3);
  }
}

TEST(RobotSimulatedRobotTest, JointMoveReachesItsTarget) {
  auto robot = SimulatedRobot::Create(Puma());
  Eigen::VectorXd target(6);
  target << 0.5, 0.4, -1.5, 0.3, 1.0, -0.2;
  const MotionResult r = robot->MoveJoints(target);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_LT((robot->q() - target).norm(), 1e-3);
  EXPECT_LT(r.position_error, 1e-4);
  // a target outside the limits is refused before moving
  target[4] = 4.0;
  const MotionResult bad = robot->MoveJoints(target);
  EXPECT_EQ(bad.status, MotionStatus::kUnreachable);
  EXPECT_THAT(bad.reason, HasSubstr("joint 'joint5': target 4 outside"));
}

TEST(RobotSimulatedRobotTest, UnreachableLineIsRefusedBeforeMoving) {
  const Eigen::Isometry3d start = ToolDown({0.22, 0.22, 0.45});
  auto robot = SimulatedRobot::Create(Puma(), {}, PumaConfiguration(start));
  const Eigen::VectorXd q_before = robot->q();
  const double t_before = robot->time();
  const MotionResult r = robot->MoveLinear(ToolDown({0.9, 0.22, 0.45}));
  EXPECT_EQ(r.status, MotionStatus::kUnreachable);
  EXPECT_THAT(r.reason, HasSubstr("the straight line is not feasible at"));
  EXPECT_EQ(robot->time(), t_before);
  EXPECT_LT((robot->q() - q_before).norm(), 1e-12);
}

TEST(RobotSimulatedRobotTest, GrippedObjectFollowsTheToolAndStaysWhereReleased) {
  const Eigen::Vector3d p_obj(0.22, 0.223, 0.429);
  auto robot = SimulatedRobot::Create(
      Puma(), {}, PumaConfiguration(ToolDown(p_obj + Eigen::Vector3d(0, 0, 0.05))));
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation() = p_obj;
  robot->AddObject("cyl1", ObjectShape::kCylinder, Eigen::Vector3d(0.04, 0.04, 0.06), 0.1, X_WO);
  robot->AddObject("cube1", ObjectShape::kBox, Eigen::Vector3d(0.03, 0.03, 0.03), 0.05,
                   Eigen::Translation3d(0.30, 0.06, 0.45) * Eigen::Isometry3d::Identity());
  EXPECT_EQ(robot->GripperCounts(), 4939);
  // approach, grip
  ASSERT_TRUE(robot->MoveLinear(ToolDown(p_obj)).ok());
  ASSERT_TRUE(robot->CloseGripper().ok());
  ASSERT_TRUE(robot->GrippedObject().has_value());
  EXPECT_EQ(*robot->GrippedObject(), "cyl1");
  EXPECT_NEAR(robot->GripperWidth(), 0.04, 1e-6);
  EXPECT_EQ(robot->GripperCounts(), 2692);
  const Eigen::Isometry3d X_TO = robot->ToolPose().inverse() * robot->ObjectPose("cyl1");
  // along the carry, Simbody's pose of the welded body (not FK x offset) is the reported pose and
  // keeps the grasp offset from Simbody's tool pose
  int samples = 0;
  double worst_body = 0.0, worst_offset = 0.0;
  robot->SetSetpointObserver([&](double, const Eigen::VectorXd&) {
    const Eigen::Isometry3d body = robot->SimbodyObjectPose("cyl1");
    const Eigen::Isometry3d reported = robot->ObjectPose("cyl1");
    const Eigen::Isometry3d offset = robot->SimbodyToolPose().inverse() * body;
    worst_body = std::max({worst_body, (body.translation() - reported.translation()).norm(),
                           RotationError(body.linear(), reported.linear()).norm()});
    worst_offset = std::max({worst_offset, (offset.translation() - X_TO.translation()).norm(),
                             RotationError(offset.linear(), X_TO.linear()).norm()});
    ++samples;
  });
  // depart, transfer: the object follows the tool
  const Eigen::Vector3d p_place(0.125, 0.245, 0.46);
  ASSERT_TRUE(robot->MoveLinear(ToolDown(p_obj + Eigen::Vector3d(0, 0, 0.05))).ok());
  const Eigen::Isometry3d X_TO_1 = robot->ToolPose().inverse() * robot->ObjectPose("cyl1");
  EXPECT_LT((X_TO_1.translation() - X_TO.translation()).norm(), 1e-5);
  ASSERT_TRUE(robot->MoveLinear(ToolDown(p_place + Eigen::Vector3d(0, 0, 0.05))).ok());
  ASSERT_TRUE(robot->MoveLinear(ToolDown(p_place)).ok());
  const Eigen::Isometry3d X_TO_2 = robot->ToolPose().inverse() * robot->ObjectPose("cyl1");
  EXPECT_LT((X_TO_2.translation() - X_TO.translation()).norm(), 1e-5);
  EXPECT_LT(RotationError(X_TO_2.linear(), X_TO.linear()).norm(), 1e-5);
  robot->SetSetpointObserver(nullptr);
  std::printf("carry: %d samples, Simbody body vs reported pose %.3g, vs grasp offset %.3g\n",
              samples, worst_body, worst_offset);
  EXPECT_GT(samples, 50);
  EXPECT_LT(worst_body, 1e-9);
  EXPECT_LT(worst_offset, 1e-9);
  // ungrip, depart: the object stays where it was released
  ASSERT_TRUE(robot->OpenGripper().ok());
  EXPECT_FALSE(robot->GrippedObject().has_value());
  EXPECT_EQ(robot->GripperCounts(), 4939);
  const Eigen::Isometry3d released = robot->ObjectPose("cyl1");
  EXPECT_LT((released.translation() - p_place).norm(), 1e-3);
  // no supports and nothing below: it stays where it was released
  ASSERT_TRUE(robot->LastRelease().has_value());
  EXPECT_EQ(robot->LastRelease()->object, "cyl1");
  EXPECT_EQ(robot->LastRelease()->support, "");
  EXPECT_EQ(robot->LastRelease()->drop, 0.0);
  EXPECT_LT((robot->SimbodyObjectPose("cyl1").translation() - released.translation()).norm(),
            1e-15);
  ASSERT_TRUE(robot->MoveLinear(ToolDown(p_place + Eigen::Vector3d(0, 0, 0.05))).ok());
  ASSERT_TRUE(robot->Advance(0.3).ok());
  EXPECT_LT((robot->ObjectPose("cyl1").translation() - released.translation()).norm(), 1e-9);
  // the other object never moved
  EXPECT_LT((robot->ObjectPose("cube1").translation() - Eigen::Vector3d(0.30, 0.06, 0.45)).norm(),
            1e-9);
}

// Parallel jaws centre the part they close on: a part 6 mm off the jaw centre along the closing
// axis (tool y = world -y with the tool pointing down) is pushed to the centre and gripped, and
// carried with no offset along that axis.
TEST(RobotSimulatedRobotTest, JawsCentreAnOffCentrePartAndGripIt) {
  const Eigen::Vector3d p_tool(0.22, 0.223, 0.429);
  for (const double offset : {0.006, -0.006, 0.0004}) {
    auto robot = SimulatedRobot::Create(Puma(), {}, PumaConfiguration(ToolDown(p_tool)));
    const Eigen::Isometry3d X_WT = robot->ToolPose();
    const Eigen::Vector3d c_W = X_WT.linear() * Eigen::Vector3d::UnitY();
    const Eigen::Vector3d p_obj = X_WT.translation() + offset * c_W;
    robot->AddObject("cyl1", ObjectShape::kCylinder, Eigen::Vector3d(0.04, 0.04, 0.06), 0.1,
                     Eigen::Translation3d(p_obj) * Eigen::Isometry3d::Identity());
    ASSERT_TRUE(robot->CloseGripper().ok());
    ASSERT_TRUE(robot->GrippedObject().has_value()) << "offset " << offset;
    EXPECT_NEAR(robot->GripperWidth(), 0.04, 1e-6);
    const Eigen::Vector3d p_TO =
        (robot->ToolPose().inverse() * robot->ObjectPose("cyl1")).translation();
    EXPECT_NEAR(p_TO.y(), 0.0, 1e-9) << "offset " << offset;
    // pushed along the closing axis only
    EXPECT_NEAR(p_TO.x(), 0.0, 1e-4);
    EXPECT_NEAR(p_TO.z(), 0.0, 1e-4);
  }
  // a part wider than the open jaws' reach of it (centre outside the gap) is not gripped
  auto robot = SimulatedRobot::Create(Puma(), {}, PumaConfiguration(ToolDown(p_tool)));
  const Eigen::Isometry3d X_WT = robot->ToolPose();
  const Eigen::Vector3d c_W = X_WT.linear() * Eigen::Vector3d::UnitY();
  robot->AddObject(
      "cyl1", ObjectShape::kCylinder, Eigen::Vector3d(0.04, 0.04, 0.06), 0.1,
      Eigen::Translation3d(X_WT.translation() + 0.05 * c_W) * Eigen::Isometry3d::Identity());
  ASSERT_TRUE(robot->CloseGripper().ok());
  EXPECT_FALSE(robot->GrippedObject().has_value());
}

// A robot holding a 4 cm x 6 cm cylinder gripped at its centre p (tool down), so the cylinder's
// bottom is at p.z - 0.03.
std::unique_ptr<SimulatedRobot> HoldingACylinder(const Eigen::Vector3d& p) {
  auto robot = SimulatedRobot::Create(Puma(), {}, PumaConfiguration(ToolDown(p)));
  robot->AddObject("cyl1", ObjectShape::kCylinder, Eigen::Vector3d(0.04, 0.04, 0.06), 0.1,
                   Eigen::Translation3d(p) * Eigen::Isometry3d::Identity());
  EXPECT_TRUE(robot->CloseGripper().ok());
  EXPECT_TRUE(robot->GrippedObject().has_value());
  return robot;
}

// a horizontal box with its top face at height `top`, centred under (x, y)
Eigen::Isometry3d BoxBelow(double x, double y, double top, double height) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, top - 0.5 * height));
}

TEST(RobotSimulatedRobotTest, ReleasedPartDropsOntoTheSupportBelow) {
  const Eigen::Vector3d p(0.22, 0.223, 0.45);
  auto robot = HoldingACylinder(p);
  const double bottom = robot->SimbodyObjectPose("cyl1").translation().z() - 0.03;
  // a tray 2 cm below the part's bottom, and a table further down
  robot->AddSupport("table", Eigen::Vector3d(1.0, 1.0, 0.05), BoxBelow(0.2, 0.2, 0.30, 0.05));
  robot->AddSupport("tray", Eigen::Vector3d(0.2, 0.15, 0.02),
                    BoxBelow(p.x() + 0.03, p.y() - 0.02, bottom - 0.02, 0.02));
  const Eigen::Isometry3d before = robot->ObjectPose("cyl1");
  ASSERT_TRUE(robot->OpenGripper().ok());
  ASSERT_TRUE(robot->LastRelease().has_value());
  EXPECT_EQ(robot->LastRelease()->object, "cyl1");
  EXPECT_EQ(robot->LastRelease()->support, "tray");
  EXPECT_NEAR(robot->LastRelease()->drop, 0.02, 1e-12);
  const Eigen::Isometry3d after = robot->ObjectPose("cyl1");
  EXPECT_NEAR(after.translation().z() - 0.03, bottom - 0.02, 1e-12);  // its bottom on the tray top
  EXPECT_LT((after.translation().head<2>() - before.translation().head<2>()).norm(), 1e-15);
  EXPECT_LT(RotationError(after.linear(), before.linear()).norm(), 1e-15);
  EXPECT_LT((robot->SimbodyObjectPose("cyl1").translation() - after.translation()).norm(), 1e-15);
  // and it stays there
  ASSERT_TRUE(robot->MoveLinear(ToolDown(p + Eigen::Vector3d(0, 0, 0.05))).ok());
  EXPECT_LT((robot->ObjectPose("cyl1").translation() - after.translation()).norm(), 1e-15);
}

TEST(RobotSimulatedRobotTest, ReleasedPartLandsOnTheObjectItIsStackedOn) {
  const Eigen::Vector3d p(0.22, 0.223, 0.45);
  auto robot = HoldingACylinder(p);
  const double bottom = robot->SimbodyObjectPose("cyl1").translation().z() - 0.03;
  robot->AddSupport("tray", Eigen::Vector3d(0.2, 0.2, 0.02),
                    BoxBelow(p.x(), p.y(), bottom - 0.05, 0.02));
  // a 3 cm cube on the tray, 1 cm off the part's axis: its top is 2 cm below the part's bottom
  robot->AddObject("cube1", ObjectShape::kBox, Eigen::Vector3d::Constant(0.03), 0.05,
                   BoxBelow(p.x() + 0.01, p.y(), bottom - 0.02, 0.03));
  // a tall post beside the part (its footprint does not reach the part's): ignored
  robot->AddObject("post", ObjectShape::kCylinder, Eigen::Vector3d(0.02, 0.02, 0.04), 0.05,
                   BoxBelow(p.x(), p.y() + 0.0301, bottom - 0.001, 0.04));
  ASSERT_TRUE(robot->OpenGripper().ok());
  EXPECT_EQ(robot->LastRelease()->support, "cube1");
  EXPECT_NEAR(robot->LastRelease()->drop, 0.02, 1e-12);
  EXPECT_NEAR(robot->ObjectPose("cyl1").translation().z() - 0.03, bottom - 0.02, 1e-12);
  // the cube did not move
  EXPECT_NEAR(robot->ObjectPose("cube1").translation().z(), bottom - 0.035, 1e-15);
}

TEST(RobotSimulatedRobotTest, ReleasedOverNothingStaysWhereReleased) {
  const Eigen::Vector3d p(0.22, 0.223, 0.45);
  auto robot = HoldingACylinder(p);
  const double bottom = robot->SimbodyObjectPose("cyl1").translation().z() - 0.03;
  // a shelf 5 mm beside the part's footprint, and one above its bottom (it would start inside)
  robot->AddSupport("beside", Eigen::Vector3d(0.1, 0.1, 0.02),
                    BoxBelow(p.x() + 0.02 + 0.005 + 0.05, p.y(), bottom - 0.01, 0.02));
  robot->AddSupport("inside", Eigen::Vector3d(0.1, 0.1, 0.02),
                    BoxBelow(p.x(), p.y(), bottom + 0.002, 0.02));
  const Eigen::Isometry3d before = robot->SimbodyObjectPose("cyl1");
  ASSERT_TRUE(robot->OpenGripper().ok());
  ASSERT_TRUE(robot->LastRelease().has_value());
  EXPECT_EQ(robot->LastRelease()->support, "");
  EXPECT_EQ(robot->LastRelease()->drop, 0.0);
  EXPECT_LT((robot->ObjectPose("cyl1").translation() - before.translation()).norm(), 1e-15);
}

TEST(RobotSimulatedRobotTest, ReleasedAtTheSurfaceDropsAlmostNothing) {
  const Eigen::Vector3d p(0.22, 0.223, 0.45);
  // the support's top exactly at, 0.5 mm below and 0.5 mm above (within the tolerance) the
  // part's bottom; a yawed tray whose corner only is under the part
  for (const double gap : {0.0, 0.0005, -0.0005}) {
    auto robot = HoldingACylinder(p);
    const double bottom = robot->SimbodyObjectPose("cyl1").translation().z() - 0.03;
    robot->AddSupport("tray", Eigen::Vector3d(0.2, 0.2, 0.02),
                      BoxBelow(p.x(), p.y(), bottom - gap, 0.02));
    ASSERT_TRUE(robot->OpenGripper().ok());
    EXPECT_EQ(robot->LastRelease()->support, "tray") << gap;
    EXPECT_NEAR(robot->LastRelease()->drop, gap, 1e-12);
    EXPECT_NEAR(robot->ObjectPose("cyl1").translation().z() - 0.03, bottom - gap, 1e-12);
  }
  auto robot = HoldingACylinder(p);
  const double bottom = robot->SimbodyObjectPose("cyl1").translation().z() - 0.03;
  // yawed 45 deg, centred 8 cm away along x: its corner reaches to 0.08 - 0.05 sqrt(2) = 0.0093 m
  // from the part's axis, 10.7 mm under the part's footprint (half width 0.02 m)
  Eigen::Isometry3d X = BoxBelow(p.x() + 0.08, p.y(), bottom - 0.01, 0.02);
  X.linear() = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  robot->AddSupport("yawed", Eigen::Vector3d(0.1, 0.1, 0.02), X);
  ASSERT_TRUE(robot->OpenGripper().ok());
  EXPECT_EQ(robot->LastRelease()->support, "yawed");
  EXPECT_NEAR(robot->LastRelease()->drop, 0.01, 1e-12);
  // the same tray not yawed: its edge is 3 cm from the part's axis, 1 cm beyond its footprint
  auto robot2 = HoldingACylinder(p);
  robot2->AddSupport("square", Eigen::Vector3d(0.1, 0.1, 0.02),
                     BoxBelow(p.x() + 0.08, p.y(), bottom - 0.01, 0.02));
  ASSERT_TRUE(robot2->OpenGripper().ok());
  EXPECT_EQ(robot2->LastRelease()->support, "");
}

TEST(RobotSimulatedRobotTest, AddSupportValidates) {
  auto robot = SimulatedRobot::Create(Puma());
  const Eigen::Vector3d size(0.2, 0.2, 0.02);
  robot->AddSupport("tray", size, Eigen::Isometry3d::Identity());
  robot->AddObject("cube", ObjectShape::kBox, Eigen::Vector3d::Constant(0.03), 0.05,
                   Eigen::Isometry3d::Identity());
  EXPECT_THAT(robot->SupportNames(), ::testing::ElementsAre("tray"));
  const auto message = [&](const std::string& name, const Eigen::Vector3d& s,
                           const Eigen::Isometry3d& X) -> std::string {
    try {
      robot->AddSupport(name, s, X);
    } catch (const DataError& e) {
      return e.what();
    }
    return "no error";
  };
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  EXPECT_THAT(message("", size, I), HasSubstr("needs a name"));
  EXPECT_THAT(message("tray", size, I), HasSubstr("support 'tray' exists already"));
  EXPECT_THAT(message("cube", size, I), HasSubstr("'cube' is the name of an object"));
  EXPECT_THAT(message("flat", Eigen::Vector3d(0.2, 0.2, 0.0), I), HasSubstr("positive sizes"));
  EXPECT_THAT(message("neg", Eigen::Vector3d(-0.2, 0.2, 0.1), I), HasSubstr("positive sizes"));
  EXPECT_THAT(message("inf", Eigen::Vector3d(0.2, INFINITY, 0.1), I), HasSubstr("positive sizes"));
  Eigen::Isometry3d tilted = I;
  tilted.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_THAT(message("tilted", size, tilted), HasSubstr("must be horizontal"));
  EXPECT_THROW(robot->AddObject("tray", ObjectShape::kBox, Eigen::Vector3d::Constant(0.03), 0.05,
                                Eigen::Isometry3d::Identity()),
               DataError);
  EXPECT_THROW(robot->SimbodyObjectPose("nope"), DataError);
  EXPECT_FALSE(robot->LastRelease().has_value());
}

// One joint of mass m against a one-sided spring-damper stop (k = m w^2, c = 2 zeta m w), hit at
// speed v0: the largest penetration and the speed it leaves with (RK4, small steps).
struct StopImpact {
  double penetration = 0.0, exit_speed = 0.0;
};
StopImpact ImpactOnAStop(double w, double zeta, double v0) {
  double x = 0.0, v = v0, x_max = 0.0;
  const double h = 1e-4 / w;
  const auto a = [&](double xx, double vv) {
    return xx > 0.0 ? std::min(0.0, -w * w * xx - 2.0 * zeta * w * vv) : 0.0;
  };
  for (int k = 0; k < 1000000 && (x > 0.0 || k == 0); ++k) {
    const double k1x = v, k1v = a(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = a(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = a(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = a(x + h * k3x, v + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    x_max = std::max(x_max, x);
  }
  return {x_max, -v};
}

// A pendulum: one revolute joint about y, 1 kg at 0.2 m along x (M_11 = 0.041 kg m^2), limits
// +-0.3 rad; with gravity it falls toward +q, onto its upper stop.
const RobotModel& Pendulum() {
  static const RobotModel m = ParseRobotModel(
      "<?xml version=\"1.0\"?>\n<robot name=\"pendulum\">\n  <link name=\"base\"/>\n"
      "  <joint name=\"j1\" type=\"revolute\">\n"
      "    <parent link=\"base\"/><child link=\"arm\"/><axis xyz=\"0 1 0\"/>\n"
      "    <limit lower=\"-0.3\" upper=\"0.3\" effort=\"10\" velocity=\"2\"/>\n"
      "    <dynamics damping=\"0.02\"/>\n  </joint>\n"
      "  <link name=\"arm\"><inertial><origin xyz=\"0.2 0 0\"/><mass value=\"1\"/>"
      "<inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/>"
      "</inertial></link>\n</robot>\n",
      "pendulum.urdf");
  return m;
}

// Servo, gravity and joint damping off, the pendulum hits its upper stop at 0.5 rad/s. With
// k = M_11 w^2 and c = 2 zeta M_11 w, penetration and rebound speed are those of the linear
// one-sided oscillator of natural frequency w and damping ratio zeta (for zeta = 0, 0.5, 1).
// On the PUMA's base joint, where the other joints are free, the penetration is smaller (the
// stop sees 1/(M^-1)_11 < M_11), but bounded by v0/w.
TEST(RobotSimulatedRobotTest, JointStopCatchesAJointWithItsStiffnessAndDampingRatio) {
  const double v0 = 0.5;
  for (const double zeta : {0.0, 0.5, 1.0}) {
    SimulationConfig config;
    config.servo = false;
    config.gravity = 0.0;
    config.joint_damping = false;
    config.accuracy = 1e-7;
    config.stop_damping_ratio = zeta;
    for (const RobotModel* m : {&Pendulum(), &Puma()}) {
      const KinematicChain& chain = m->chain;
      Eigen::VectorXd q0 = Eigen::VectorXd::Zero(chain.num_joints());
      if (m == &Puma()) q0 << 0.0, 0.5, -1.8, 0.0, 1.3, 0.0;
      q0[0] = chain.joint(0).upper - 0.005;
      auto robot = SimulatedRobot::Create(*m, config, q0);
      robot->SetState(q0, Eigen::VectorXd::Unit(chain.num_joints(), 0) * v0);
      const double w = 2.0 * M_PI * config.stop_frequency_hz;
      double penetration = 0.0, exit_speed = 0.0;
      bool hit = false;
      for (int k = 0; k < 1000; ++k) {
        ASSERT_TRUE(robot->Advance(1e-4).ok()) << robot->failure();
        const double x = robot->q()[0] - chain.joint(0).upper;
        penetration = std::max(penetration, x);
        if (x > 0.0) hit = true;
        if (hit && x < -1e-4) {
          exit_speed = -robot->v()[0];
          break;
        }
      }
      const StopImpact expected = ImpactOnAStop(w, zeta, v0);
      std::printf(
          "%s, zeta %.1f: penetration %.4g rad (oscillator %.4g), leaves at %.4g rad/s "
          "(oscillator %.4g)\n",
          m->name.c_str(), zeta, penetration, expected.penetration, exit_speed,
          expected.exit_speed);
      ASSERT_TRUE(hit);
      if (m == &Pendulum()) {
        EXPECT_NEAR(penetration, expected.penetration, 1e-3 * expected.penetration) << zeta;
        EXPECT_NEAR(exit_speed, expected.exit_speed, 1e-3 * v0) << zeta;
      } else {
        EXPECT_GT(penetration, 0.5 * expected.penetration) << zeta;
        EXPECT_LT(penetration, expected.penetration) << zeta;
        EXPECT_LE(exit_speed, 1.01 * v0) << zeta;
      }
    }
  }
}

// Servo off, gravity on: the pendulum falls onto its upper stop and comes to rest there, where
// the stop holds the gravity torque: k x = m g l cos(q).
TEST(RobotSimulatedRobotTest, JointStopHoldsAPendulumAgainstGravity) {
  SimulationConfig config;
  config.servo = false;
  config.stop_damping_ratio = 1.0;
  auto robot = SimulatedRobot::Create(Pendulum(), config, Eigen::VectorXd::Zero(1));
  ASSERT_TRUE(robot->Advance(3.0).ok()) << robot->failure();
  const double q = robot->q()[0], x = q - 0.3;
  const double w = 2.0 * M_PI * config.stop_frequency_hz, k = 0.041 * w * w;
  const double torque = 1.0 * 9.81 * 0.2 * std::cos(q);
  std::printf("pendulum on its stop: x = %.4g rad, k x = %.5g N m, gravity torque %.5g N m\n", x,
              k * x, torque);
  EXPECT_LT(std::abs(robot->v()[0]), 1e-6);
  EXPECT_NEAR(k * x, torque, 1e-4 * torque);
}

// Teleoperation commanded into joint 6's upper limit (a rotation about its axis, 1 rad/s, from
// 0.1 rad below it): the periods that hit it report `limited`, the set-point never leaves the
// limits and ends on the limit, and the command does not wind up past it.
TEST(RobotSimulatedRobotTest, TeleopIntoAJointLimitIsClampedAndReported) {
  const KinematicChain& chain = Puma().chain;
  Eigen::VectorXd q0 = PumaConfiguration(ToolDown({0.22, 0.22, 0.45}));
  q0[5] = chain.joint(5).upper - 0.1;
  auto robot = SimulatedRobot::Create(Puma(), {}, q0);
  Eigen::Isometry3d X;
  Eigen::MatrixXd J;
  chain.CalcToolPoseAndJacobian(q0, &X, &J);
  Eigen::Matrix<double, 6, 1> V = Eigen::Matrix<double, 6, 1>::Zero();
  V.head<3>() = J.col(5).head<3>().normalized();  // joint 6's axis in the world
  int limited = 0;
  double worst_outside = 0.0;
  robot->SetSetpointObserver([&](double, const Eigen::VectorXd& sp) {
    for (int i = 0; i < 6; ++i) {
      worst_outside =
          std::max({worst_outside, sp[i] - chain.joint(i).upper, chain.joint(i).lower - sp[i]});
    }
  });
  for (int k = 0; k < 30; ++k) {
    const TeleopReport rep = robot->StepTeleop(V, 0.01);
    ASSERT_EQ(rep.status, MotionStatus::kOk) << rep.reason;
    if (rep.limited) ++limited;
    if (k < 8) {
      EXPECT_FALSE(rep.limited) << k;  // 0.08 rad of the 0.1 rad to go
    }
  }
  std::printf("teleop into joint 6's limit: %d of 30 periods limited, set-point %.3g rad past it\n",
              limited, worst_outside);
  EXPECT_GE(limited, 15);
  EXPECT_LE(worst_outside, 0.0);
  EXPECT_NEAR(robot->setpoint()[5], chain.joint(5).upper, 1e-12);
  // re-anchored: the command is where the clamped set-point puts the tool, so an opposite
  // command moves the joint back at once
  EXPECT_LT((robot->CommandedToolPose().translation() -
             chain.CalcToolPose(robot->setpoint()).translation())
                .norm(),
            1e-9);
  const TeleopReport back = robot->StepTeleop(-V, 0.01);
  EXPECT_FALSE(back.limited);
  EXPECT_LT(robot->setpoint()[5], chain.joint(5).upper - 0.005);
}

// the set-point trajectory of one motion, one sample a tick (time, set-point), starting with the
// set-point before it
struct SetpointLog {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q;
  void Attach(SimulatedRobot* robot) {
    t = {robot->time()};
    q = {robot->setpoint()};
    robot->SetSetpointObserver([this](double time, const Eigen::VectorXd& sp) {
      t.push_back(time);
      q.push_back(sp);
    });
  }
  // the largest |velocity| and |acceleration| of f(q) by finite differences
  template <class F>
  std::pair<double, double> Extremes(F f) const {
    double v_max = 0.0, a_max = 0.0, v_prev = 0.0;
    for (size_t k = 1; k < t.size(); ++k) {
      const double dt = t[k] - t[k - 1];
      const double v = f(q[k - 1], q[k]) / dt;
      v_max = std::max(v_max, std::abs(v));
      const double dt_mid = k == 1 ? dt : 0.5 * (t[k] - t[k - 2]);
      a_max = std::max(a_max, std::abs(v - v_prev) / dt_mid);
      v_prev = v;
    }
    return {v_max, a_max};
  }
};

TEST(RobotSimulatedRobotTest, JointMoveRespectsItsVelocityAndAccelerationLimits) {
  const KinematicChain& chain = Puma().chain;
  auto robot = SimulatedRobot::Create(Puma());
  MotionLimits limits;
  limits.joint_speed_fraction = 0.4;
  limits.joint_acceleration = 3.0;
  Eigen::VectorXd target(6);
  target << 1.2, 0.4, -1.5, 0.3, 1.0, -0.2;
  SetpointLog log;
  log.Attach(robot.get());
  const Eigen::VectorXd start = robot->setpoint();
  ASSERT_TRUE(robot->MoveJoints(target, limits).ok());
  ASSERT_GT(log.t.size(), 50u);
  for (int i = 0; i < 6; ++i) {
    const auto [v, a] = log.Extremes(
        [i](const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) { return q1[i] - q0[i]; });
    const double v_lim = limits.joint_speed_fraction * chain.joint(i).velocity_limit;
    std::printf("MOVE joint %d: |v| <= %.4g (limit %.4g), |a| <= %.4g (limit %.4g)\n", i + 1, v,
                v_lim, a, limits.joint_acceleration);
    EXPECT_LE(v, v_lim * (1 + 1e-9)) << i;
    EXPECT_LE(a, limits.joint_acceleration * (1 + 1e-9)) << i;
  }
  // the limiting joint (joint 3: 1.5 rad at 0.8 rad/s) reaches both limits
  const auto [v3, a3] = log.Extremes(
      [](const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) { return q1[2] - q0[2]; });
  EXPECT_GT(v3, 0.99 * limits.joint_speed_fraction * chain.joint(2).velocity_limit);
  EXPECT_GT(a3, 0.99 * limits.joint_acceleration);
  // the set-points lie on the straight joint-space line
  for (const Eigen::VectorXd& q : log.q) {
    const double s = (q - start).dot(target - start) / (target - start).squaredNorm();
    EXPECT_LT((q - (start + s * (target - start))).norm(), 1e-12);
  }
}

TEST(RobotSimulatedRobotTest, StraightLineMoveRespectsItsVelocityAndAccelerationLimits) {
  const KinematicChain& chain = Puma().chain;
  auto robot = SimulatedRobot::Create(Puma(), {}, PumaConfiguration(ToolDown({0.22, 0.10, 0.45})));
  MotionLimits limits;
  limits.linear_speed = 0.15;
  limits.linear_acceleration = 0.8;
  limits.angular_speed = 1.0;
  limits.angular_acceleration = 4.0;
  Eigen::Isometry3d target = ToolDown({0.18, 0.24, 0.42});
  target.linear() = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()) * target.linear();
  SetpointLog log;
  log.Attach(robot.get());
  ASSERT_TRUE(robot->MoveLinear(target, limits).ok());
  ASSERT_GT(log.t.size(), 50u);
  const auto [v, a] = log.Extremes([&](const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
    return (chain.CalcToolPose(q1).translation() - chain.CalcToolPose(q0).translation()).norm();
  });
  const auto [w, alpha] = log.Extremes([&](const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
    return RotationError(chain.CalcToolPose(q1).linear(), chain.CalcToolPose(q0).linear()).norm();
  });
  std::printf(
      "MOVES: |v| <= %.4g m/s, |a| <= %.4g m/s^2, |w| <= %.4g rad/s, |alpha| <= %.4g "
      "rad/s^2\n",
      v, a, w, alpha);
  // finite differences of IK solutions (1e-8 m): a small allowance on the accelerations
  EXPECT_LE(v, limits.linear_speed * (1 + 1e-6));
  EXPECT_LE(a, limits.linear_acceleration * (1 + 1e-3));
  EXPECT_LE(w, limits.angular_speed * (1 + 1e-6));
  EXPECT_LE(alpha, limits.angular_acceleration * (1 + 1e-3));
  EXPECT_GT(v, 0.9 * limits.linear_speed);  // this line cruises at the linear speed limit
}

TEST(RobotSimulatedRobotTest, TrapezoidProfileKeepsItsLimitsAndEndsAtOne) {
  // (v_max, a_max): triangular (v_max never reached), trapezoidal, and the boundary case
  for (const auto& [v_max, a_max] :
       std::vector<std::pair<double, double>>{{10.0, 4.0}, {0.5, 2.0}, {2.0, 4.0}, {0.05, 100.0}}) {
    const TrapezoidProfile p = TrapezoidProfile::Make(v_max, a_max);
    const bool triangular = v_max * v_max / a_max >= 1.0;
    EXPECT_EQ(p.t_cruise == 0.0, triangular) << v_max << " " << a_max;
    if (triangular) {
      EXPECT_NEAR(p.duration, 2.0 / std::sqrt(a_max), 1e-12);
    } else {
      EXPECT_NEAR(p.duration, 1.0 / v_max + v_max / a_max, 1e-12);
    }
    EXPECT_EQ(p.Position(0.0), 0.0);
    EXPECT_NEAR(p.Position(p.duration), 1.0, 1e-15);
    EXPECT_EQ(p.Position(p.duration + 1.0), 1.0);
    EXPECT_EQ(p.Velocity(p.duration + 1.0), 0.0);
    const int n = 20000;
    const double h = p.duration / n;
    double v_prev = 0.0, s_prev = 0.0, v_top = 0.0;
    for (int k = 1; k <= n; ++k) {
      const double t = k * h, s = p.Position(t), v = p.Velocity(t);
      EXPECT_GE(s, s_prev);
      EXPECT_LE(v, v_max * (1 + 1e-12));
      EXPECT_LE(std::abs(v - v_prev) / h, a_max * (1 + 1e-9)) << t;
      // Velocity is the derivative of Position
      EXPECT_NEAR((s - s_prev) / h, 0.5 * (v + v_prev), 0.5 * a_max * h) << t;
      v_top = std::max(v_top, v);
      v_prev = v;
      s_prev = s;
    }
    EXPECT_NEAR(v_top, triangular ? std::sqrt(a_max) : v_max, a_max * h);
  }
}

TEST(RobotSimulatedRobotTest, PdGravityServoHoldsAndMoves) {
  SimulationConfig config;
  config.servo_type = "pd_gravity";
  const Eigen::VectorXd q0 = PumaConfiguration(ToolDown({0.22, 0.22, 0.45}));
  auto robot = SimulatedRobot::Create(Puma(), config, q0);
  ASSERT_TRUE(robot->Advance(1.0).ok());
  EXPECT_LT((robot->q() - q0).norm(), 1e-6);
  const MotionResult l = robot->MoveLinear(ToolDown({0.20, 0.25, 0.42}));
  std::printf("pd_gravity MOVES: %.3g s, final error %.3g m\n", l.duration, l.position_error);
  ASSERT_TRUE(l.ok()) << l.reason;
  Eigen::VectorXd target(6);
  target << 0.5, 0.4, -1.5, 0.3, 1.0, -0.2;
  const MotionResult r = robot->MoveJoints(target);
  std::printf("pd_gravity MOVE: %.3g s, final error %.3g m\n", r.duration, r.position_error);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_LT((robot->q() - target).norm(), 1e-3);
}

TEST(RobotSimulatedRobotTest, ResolvedRateAtOneKilohertzTracks) {
  SimulationConfig config;
  config.setpoint_rate_hz = 1000.0;
  const Eigen::Isometry3d X0 = ToolDown({0.17, 0.22, 0.45});
  auto robot = SimulatedRobot::Create(Puma(), config, PumaConfiguration(X0));
  Eigen::Matrix<double, 6, 1> V = Eigen::Matrix<double, 6, 1>::Zero();
  V[3] = 0.1;
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    const TeleopReport rep = robot->StepTeleop(V, 0.01);
    ASSERT_EQ(rep.status, MotionStatus::kOk) << rep.reason;
    EXPECT_FALSE(rep.limited);
    worst = std::max(worst, rep.position_error);
  }
  const Eigen::Vector3d moved = robot->ToolPose().translation() - X0.translation();
  std::printf("resolved rate at 1 kHz: worst tracking error %.3g m, moved %.4f m along x\n", worst,
              moved.x());
  EXPECT_LT(worst, 1.5e-3);
  EXPECT_NEAR(moved.x(), 0.1, 3e-3);
  EXPECT_NEAR(moved.y(), 0.0, 1e-3);
  EXPECT_NEAR(moved.z(), 0.0, 1e-3);
}

TEST(RobotSimulatedRobotTest, ClosingOnNothingClosesFully) {
  auto robot = SimulatedRobot::Create(Puma());
  ASSERT_TRUE(robot->CloseGripper().ok());
  EXPECT_FALSE(robot->GrippedObject().has_value());
  EXPECT_NEAR(robot->GripperWidth(), 0.0, 1e-12);
  EXPECT_EQ(robot->GripperCounts(), 445);
}

TEST(RobotSimulatedRobotTest, SecondArmMovesAndTeleoperates) {
  auto robot =
      SimulatedRobot::Create(Arm4(), {}, Arm4().chain.Clamp(Eigen::Vector4d(0.2, 0.05, 0.3, -0.4)));
  Eigen::Vector4d target(-0.4, 0.1, 0.6, 0.5);
  const MotionResult j = robot->MoveJoints(target);
  ASSERT_TRUE(j.ok()) << j.reason;
  EXPECT_LT((robot->q() - target).norm(), 2e-3);
  // a goal position reached by a nearby configuration, so the line between stays in the workspace
  Eigen::Isometry3d goal =
      Arm4().chain.CalcToolPose(target + Eigen::Vector4d(0.15, -0.03, 0.2, -0.2));
  const MotionResult l = robot->MoveLinear(goal);
  ASSERT_TRUE(l.ok()) << l.reason;
  EXPECT_LT((robot->ToolPose().translation() - goal.translation()).norm(), 0.5e-3);
  Eigen::Matrix<double, 6, 1> V = Eigen::Matrix<double, 6, 1>::Zero();
  V[5] = 0.05;
  const Eigen::Vector3d p0 = robot->ToolPose().translation();
  double worst = 0.0;
  for (int k = 0; k < 40; ++k) worst = std::max(worst, robot->StepTeleop(V, 0.01).position_error);
  EXPECT_LT(worst, 2e-3);
  EXPECT_NEAR(robot->ToolPose().translation().z() - p0.z(), 0.02, 2e-3);
}

TEST(RobotSimulatedRobotTest, EveryIntegratorRuns) {
  for (const std::string& name : IntegratorNames()) {
    SimulationConfig config;
    config.integrator = name;
    if (name == "SemiExplicitEuler" || name == "RungeKutta3") config.fixed_step = 0.002;
    const Eigen::Isometry3d X0 = ToolDown({0.17, 0.22, 0.45});
    auto robot = SimulatedRobot::Create(Puma(), config, PumaConfiguration(X0));
    Eigen::Matrix<double, 6, 1> V = Eigen::Matrix<double, 6, 1>::Zero();
    V[4] = 0.1;
    double worst = 0.0;
    for (int k = 0; k < 30; ++k) {
      const TeleopReport rep = robot->StepTeleop(V, 0.01);
      ASSERT_EQ(rep.status, MotionStatus::kOk) << name << ": " << rep.reason;
      worst = std::max(worst, rep.position_error);
    }
    std::printf("%s: worst tracking error %.3g m over 0.3 s\n", name.c_str(), worst);
    EXPECT_LT(worst, 3e-3) << name;
  }
}

TEST(RobotSimulatedRobotTest, NanIsReportedNotPropagated) {
  auto robot = SimulatedRobot::Create(Puma());
  robot->SetState(Eigen::VectorXd::Zero(6), Eigen::VectorXd::Constant(6, std::nan("")));
  const MotionResult r = robot->Advance(0.01);
  EXPECT_EQ(r.status, MotionStatus::kSimulationFailed);
  EXPECT_TRUE(robot->failed());
  EXPECT_THAT(r.reason, HasSubstr("NaN"));
  EXPECT_EQ(robot->MoveJoints(Eigen::VectorXd::Zero(6)).status, MotionStatus::kSimulationFailed);
}

// num_steps counts the integrator's internal steps, after each of which q and u are checked: with
// a fixed 1 ms step a 10 ms set-point period is ten steps, and a NaN is caught at the first step.
TEST(RobotSimulatedRobotTest, EveryInternalStepIsCountedAndChecked) {
  SimulationConfig config;
  config.integrator = "SemiExplicitEuler";
  config.fixed_step = 1e-3;
  auto robot = SimulatedRobot::Create(Puma(), config);
  ASSERT_TRUE(robot->Advance(0.1).ok());
  EXPECT_EQ(robot->num_steps(), 100);
  robot->SetState(robot->q(), Eigen::VectorXd::Constant(6, std::nan("")));
  const MotionResult r = robot->Advance(0.01);
  EXPECT_EQ(r.status, MotionStatus::kSimulationFailed);
  std::printf("NaN: %s\n", r.reason.c_str());
  EXPECT_THAT(r.reason, HasSubstr("NaN in the velocities at t = 0.100000 s"));
  // unstable steps (20 ms on the 50 Hz stops) with 1 s set-point periods: the blow-up is reported
  // at the step where it happens (here Simbody's own NaN check fires first), not a period later
  SimulationConfig unstable = config;
  unstable.fixed_step = 0.02;
  unstable.setpoint_rate_hz = 1.0;
  unstable.servo = false;
  auto blowing_up =
      SimulatedRobot::Create(Puma(), unstable, PumaConfiguration(ToolDown({0.22, 0.22, 0.45})));
  const MotionResult b = blowing_up->Advance(60.0);
  ASSERT_EQ(b.status, MotionStatus::kSimulationFailed);
  std::printf("unstable: %s\n", b.reason.c_str());
  const double t_fail = std::stod(b.reason.substr(b.reason.find("t = ") + 4));
  EXPECT_NEAR(std::remainder(t_fail, 0.02), 0.0, 1e-9);
  EXPECT_GT(std::abs(std::remainder(t_fail, 1.0)), 0.01);
  // error-controlled: more steps than set-point periods where the dynamics are fast
  SimulationConfig free;
  free.servo = false;
  auto falling =
      SimulatedRobot::Create(Puma(), free, PumaConfiguration(ToolDown({0.22, 0.22, 0.45})));
  ASSERT_TRUE(falling->Advance(0.5).ok());
  std::printf("free arm, 0.5 s: %lld steps\n", falling->num_steps());
  EXPECT_GT(falling->num_steps(), 50);
}

TEST(RobotSimulatedRobotTest, ConfigRoundTripsAndIsValidated) {
  SimulationConfig c;
  c.integrator = "RungeKutta3";
  c.fixed_step = 0.001;
  c.setpoint_rate_hz = 1000;
  const std::string yaml = core::SaveYamlString(c);
  const SimulationConfig d = core::LoadYamlString<SimulationConfig>(yaml, "sim.yaml");
  EXPECT_EQ(core::SaveYamlString(d), yaml);
  EXPECT_EQ(d.integrator, "RungeKutta3");
  EXPECT_THROW(core::LoadYamlString<SimulationConfig>("integrator: Euler\n", "sim.yaml"),
               ConfigError);
  SimulationConfig bad;
  bad.integrator = "Euler";
  try {
    SimulatedRobot::Create(Puma(), bad);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("integrator: expected one of [ExponentialEuler, RungeKuttaMerson"));
  }
}

TEST(RobotSimulatedRobotTest, MotionLimitsRoundTripAndAreValidated) {
  MotionLimits m;
  m.linear_speed = 0.125;
  m.linear_acceleration = 0.75;
  m.angular_speed = 1.25;
  m.angular_acceleration = 5.5;
  m.joint_speed_fraction = 0.375;
  m.joint_acceleration = 3.25;
  const std::string yaml = core::SaveYamlString(m);
  const MotionLimits d = core::LoadYamlString<MotionLimits>(yaml, "limits.yaml");
  EXPECT_EQ(core::SaveYamlString(d), yaml);
  EXPECT_EQ(d.linear_speed, 0.125);
  EXPECT_EQ(d.joint_acceleration, 3.25);
  try {
    core::LoadYamlString<MotionLimits>("linear_speed: -0.1\n", "limits.yaml");
    FAIL() << "a negative speed was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("limits.yaml:1:15: linear_speed"));
  }
  EXPECT_THROW(core::LoadYamlString<MotionLimits>("joint_speed_fraction: 1.5\n", "limits.yaml"),
               ConfigError);
}

TEST(RobotSimulatedRobotTest, AddObjectValidates) {
  auto robot = SimulatedRobot::Create(Puma());
  robot->AddObject("a", ObjectShape::kBox, Eigen::Vector3d(0.02, 0.02, 0.02), 0.1,
                   Eigen::Isometry3d::Identity());
  EXPECT_THROW(robot->AddObject("a", ObjectShape::kBox, Eigen::Vector3d(0.02, 0.02, 0.02), 0.1,
                                Eigen::Isometry3d::Identity()),
               DataError);
  EXPECT_THROW(robot->ObjectPose("nope"), DataError);
}

}  // namespace
}  // namespace rpd::robot
