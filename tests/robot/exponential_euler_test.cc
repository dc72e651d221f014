// ExponentialEuler, the default integrator (README "ExponentialEuler"): cross-checked against
// Simbody's RungeKuttaMerson at accuracy 1e-9 on teleoperation, programmed moves and a carried
// payload, and kept stable where its constant-held part is stiff (the free arm on its stops).

#include <cmath>
#include <cstdio>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/robot/inverse_kinematics.h"
#include "framework/robot/robot_model.h"
#include "framework/robot/simulated_robot.h"
#include "tests/robot/test_support.h"

namespace rpd::robot {
namespace {

using testing::PumaUrdf;

const RobotModel& Puma() {
  static const RobotModel m = LoadRobotModel(PumaUrdf());
  return m;
}

Eigen::Isometry3d ToolDown(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X.translation() = p;
  return X;
}

Eigen::VectorXd Start() {
  Eigen::VectorXd seed(6);
  seed << 0.8, 0.5, -1.8, 0.0, 1.3, 0.0;
  return SolveIk(Puma(), ToolDown({0.20, 0.20, 0.45}), seed).q;
}

SimulationConfig Reference() {
  SimulationConfig c;
  c.integrator = "RungeKuttaMerson";
  c.accuracy = 1e-9;
  return c;
}

// the tool position after every teleoperation period of a 0.1 m/s circle with a slow yaw (the
// run of bench/robot's BM_Teleop)
std::vector<Eigen::Vector3d> Teleop(const SimulationConfig& c) {
  auto robot = SimulatedRobot::Create(Puma(), c, Start());
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < 200; ++k) {
    const double t = 0.01 * k, w = 0.1 / 0.04;
    Eigen::Matrix<double, 6, 1> V;
    V << 0, 0, 0.2 * std::sin(t), -0.1 * std::sin(w * t), 0.1 * std::cos(w * t), 0.0;
    EXPECT_TRUE(robot->StepTeleop(V, 0.01).status == MotionStatus::kOk) << robot->failure();
    points.push_back(robot->ToolPose().translation());
  }
  return points;
}

double Farthest(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    worst = std::max(worst, (a[k] - b[k]).norm());
  }
  return worst;
}

TEST(RobotExponentialEulerTest, IsTheDefault) {
  EXPECT_EQ(SimulationConfig{}.integrator, "ExponentialEuler");
}

TEST(RobotExponentialEulerTest, TeleoperationMatchesTheTightReference) {
  const SimulationConfig c;
  const double err = Farthest(Teleop(c), Teleop(Reference()));
  std::printf("teleoperation, 2 s at 100 Hz: tool %.3g mm from the reference\n", 1e3 * err);
  EXPECT_LT(err, 2e-5);  // the issue asks < 1 mm; it measures ~2e-3 mm
}

// MOVE and MOVES with a payload gripped in between: the tool at every set-point tick
TEST(RobotExponentialEulerTest, ProgrammedMovesWithAPayloadMatchTheTightReference) {
  auto run = [](const SimulationConfig& c, std::vector<Eigen::Vector3d>* points) {
    auto robot = SimulatedRobot::Create(Puma(), c, Start());
    robot->AddObject("part", ObjectShape::kBox, Eigen::Vector3d(0.02, 0.02, 0.04), 0.4,
                     ToolDown({0.20, 0.20, 0.45}));
    robot->SetSetpointObserver([&](double, const Eigen::VectorXd&) {
      points->push_back(robot->ToolPose().translation());
    });
    ASSERT_TRUE(robot->CloseGripper().ok());
    ASSERT_TRUE(robot->GrippedObject().has_value());
    Eigen::VectorXd q = robot->q();
    q[0] += 0.6;
    q[1] -= 0.2;
    ASSERT_TRUE(robot->MoveJoints(q).ok());
    const Eigen::Vector3d p = robot->ToolPose().translation();
    ASSERT_TRUE(robot->MoveLinear(ToolDown(p + Eigen::Vector3d(0.0, 0.0, -0.06))).ok());
    ASSERT_TRUE(robot->MoveLinear(ToolDown(p + Eigen::Vector3d(0.05, -0.04, 0.0))).ok());
    ASSERT_TRUE(robot->OpenGripper().ok());
  };
  std::vector<Eigen::Vector3d> fast, tight;
  run(SimulationConfig{}, &fast);
  run(Reference(), &tight);
  ASSERT_GT(fast.size(), 100u);
  const double err = Farthest(fast, tight);
  std::printf("MOVE, MOVES, 0.4 kg payload: %zu ticks, tool %.3g mm from the reference\n",
              fast.size(), 1e3 * err);
  EXPECT_LT(err, 1e-4);
}

// With the servo off the arm falls onto its stops and the wrist whirls: what the step holds
// constant (inertia coupling of the stops and dampers, Coriolis forces) is then stiff, and the
// step is cut to keep it stable (at fixed 10 ms steps this went NaN).
TEST(RobotExponentialEulerTest, FreeArmFallingOntoItsStopsStaysFinite) {
  SimulationConfig c;
  c.servo = false;
  auto robot = SimulatedRobot::Create(Puma(), c, Start());
  const MotionResult r = robot->Advance(1.0);
  std::printf("free arm, 1 s: %lld steps\n", robot->num_steps());
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_TRUE(robot->q().allFinite());
  // every joint ends within a few stop penetrations of its range
  const KinematicChain& chain = Puma().chain;
  for (int i = 0; i < 6; ++i) {
    EXPECT_GT(robot->q()[i], chain.joint(i).lower - 0.05) << i;
    EXPECT_LT(robot->q()[i], chain.joint(i).upper + 0.05) << i;
  }
}

}  // namespace
}  // namespace rpd::robot
