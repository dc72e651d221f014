// Every simulated motion ends (issue 14): a straight line whose joint path jumps to another arm
// configuration is refused before anything moves (the root cause of the executions that never
// ended), and every budget of SimulationConfig ends a motion with its status.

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

using ::testing::HasSubstr;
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

Eigen::VectorXd PumaConfiguration(const Eigen::Isometry3d& X) {
  Eigen::VectorXd seed(6);
  seed << 0.8, 0.5, -1.8, 0.0, 1.3, 0.0;
  const IkResult r = SolveIk(Puma(), X, seed);
  EXPECT_TRUE(r.ok()) << r.reason;
  return r.q;
}

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The depart of paper_case world_0001 (issue 14): lifting the gripped cylinder 47 mm, the wrist
// bend joint5 reaches its upper limit at 95 % of the line and the only IK solutions beyond lie on
// the other shoulder branch. The path planner used to take that jump for a speed problem and
// slowed the line down by the jump's 112x, four times over: 42 -> 5,852 -> 778,250 -> 1e8 IK
// points, each kept in memory (the runs that never ended and grew to gigabytes).
TEST(RobotSimulationBudgetTest, LineThatLeavesTheArmConfigurationIsRefusedAtOnce) {
  Eigen::VectorXd q0(6);
  q0 << 0.481904, 0.167588, -0.438412, 0.0, 3.412416, 0.481904;
  auto robot = SimulatedRobot::Create(Puma(), {}, q0);
  const Eigen::Isometry3d start = Puma().chain.CalcToolPose(q0);
  Eigen::Isometry3d target = start;
  target.translation().z() += 0.047181;
  const auto t0 = std::chrono::steady_clock::now();
  const MotionResult r = robot->MoveLinear(target);
  const double wall = Seconds(t0);
  std::printf("%s (%.3f s wall)\n", r.reason.c_str(), wall);
  EXPECT_EQ(r.status, MotionStatus::kUnreachable);
  EXPECT_THAT(r.reason, HasSubstr("the straight line leaves the arm's configuration at 95%"));
  EXPECT_THAT(r.reason, HasSubstr("joint 'joint5' at its upper limit 3.491"));
  EXPECT_EQ(robot->time(), 0.0);  // nothing moved
  EXPECT_LT((robot->q() - q0).norm(), 1e-12);
  EXPECT_FALSE(robot->failed());
  EXPECT_LT(wall, 1.0);
  // the arm still moves: the first half of the same line is fine
  Eigen::Isometry3d half = start;
  half.translation().z() += 0.02;
  const MotionResult ok = robot->MoveLinear(half);
  EXPECT_TRUE(ok.ok()) << ok.reason;
}

// A line that is merely too fast for the joints (continuous joint path) is slowed down, and then
// keeps the joint velocity limits; with no slow-downs allowed it is refused.
TEST(RobotSimulationBudgetTest, FastLineIsSlowedDownToTheJointVelocityLimits) {
  const KinematicChain& chain = Puma().chain;
  const Eigen::Isometry3d start = ToolDown({0.22, 0.10, 0.45});
  MotionLimits fast;
  fast.linear_speed = 3.0;
  fast.linear_acceleration = 100.0;
  auto robot = SimulatedRobot::Create(Puma(), {}, PumaConfiguration(start));
  std::vector<double> t = {robot->time()};
  std::vector<Eigen::VectorXd> q = {robot->setpoint()};
  robot->SetSetpointObserver([&](double time, const Eigen::VectorXd& sp) {
    t.push_back(time);
    q.push_back(sp);
  });
  const MotionResult r = robot->MoveLinear(ToolDown({0.22, 0.25, 0.45}), fast);
  ASSERT_TRUE(r.ok()) << r.reason;
  double worst = 0.0;
  for (size_t k = 1; k < t.size(); ++k) {
    for (int i = 0; i < 6; ++i) {
      worst = std::max(worst, std::abs(q[k][i] - q[k - 1][i]) / (t[k] - t[k - 1]) /
                                  chain.joint(i).velocity_limit);
    }
  }
  std::printf("slowed line: %.3g s, largest joint speed %.3g of its limit\n", r.duration, worst);
  EXPECT_LE(worst, 1.0 + 1e-6);
  EXPECT_GT(r.duration, 0.15 / fast.linear_speed * 2.0);  // slower than the linear limit allows

  SimulationConfig none;
  none.max_slowdowns = 0;
  auto stubborn = SimulatedRobot::Create(Puma(), none, PumaConfiguration(start));
  const MotionResult refused = stubborn->MoveLinear(ToolDown({0.22, 0.25, 0.45}), fast);
  EXPECT_EQ(refused.status, MotionStatus::kUnreachable);
  EXPECT_THAT(refused.reason, HasSubstr("times the joint velocity limits"));
  EXPECT_THAT(refused.reason, HasSubstr("after 0 slow-downs"));
  EXPECT_EQ(stubborn->time(), 0.0);
}

// A move's budget: move_time_factor times its duration at the motion limits plus the margin and
// the settling time. Slowed down beyond that, the line is refused with nothing moved.
TEST(RobotSimulationBudgetTest, LineSlowedBeyondItsBudgetIsRefused) {
  SimulationConfig tight;
  tight.move_time_factor = 1.0;
  tight.move_time_margin = 0.0;
  MotionLimits fast;
  fast.linear_speed = 3.0;
  fast.linear_acceleration = 100.0;
  auto robot =
      SimulatedRobot::Create(Puma(), tight, PumaConfiguration(ToolDown({0.22, 0.10, 0.45})));
  const MotionResult r = robot->MoveLinear(ToolDown({0.22, 0.25, 0.45}), fast);
  std::printf("%s\n", r.reason.c_str());
  EXPECT_EQ(r.status, MotionStatus::kBudgetExceeded);
  EXPECT_THAT(r.reason, HasSubstr("beyond the move's budget of"));
  EXPECT_EQ(robot->time(), 0.0);
  EXPECT_FALSE(robot->failed());
  // at the default limits the same line fits its budget
  EXPECT_TRUE(robot->MoveLinear(ToolDown({0.22, 0.25, 0.45})).ok());
}

// The robot's simulated time in all: the running motion stops where the budget ends, and every
// later one (moves, teleoperation, the gripper) returns kBudgetExceeded at once.
TEST(RobotSimulationBudgetTest, TimeBudgetEndsEveryMotion) {
  SimulationConfig c;
  c.time_budget = 0.5;
  auto robot = SimulatedRobot::Create(Puma(), c, PumaConfiguration(ToolDown({0.22, 0.2, 0.45})));
  const MotionResult r = robot->Advance(2.0);
  std::printf("%s\n", r.reason.c_str());
  EXPECT_EQ(r.status, MotionStatus::kBudgetExceeded);
  EXPECT_THAT(r.reason, HasSubstr("the simulated-time budget of 0.5 s (time_budget) is used up"));
  EXPECT_TRUE(robot->failed());
  EXPECT_EQ(robot->failure_status(), MotionStatus::kBudgetExceeded);
  EXPECT_LE(robot->time(), 0.5 + 1e-9);
  EXPECT_EQ(robot->MoveJoints(robot->q()).status, MotionStatus::kBudgetExceeded);
  EXPECT_EQ(robot->MoveLinear(ToolDown({0.22, 0.25, 0.45})).status, MotionStatus::kBudgetExceeded);
  EXPECT_EQ(robot->CloseGripper().status, MotionStatus::kBudgetExceeded);
  const TeleopReport tele = robot->StepTeleop(Eigen::Matrix<double, 6, 1>::Zero(), 0.01);
  EXPECT_EQ(tele.status, MotionStatus::kBudgetExceeded);
  // a move that would end beyond the budget is refused before it starts
  SimulationConfig d;
  d.time_budget = 1.0;
  auto other = SimulatedRobot::Create(Puma(), d, PumaConfiguration(ToolDown({0.22, 0.2, 0.45})));
  MotionLimits slow;
  slow.linear_speed = 0.01;
  const MotionResult refused = other->MoveLinear(ToolDown({0.22, 0.3, 0.45}), slow);
  EXPECT_EQ(refused.status, MotionStatus::kBudgetExceeded);
  EXPECT_THAT(refused.reason, HasSubstr("beyond the simulated-time budget of 1 s"));
  EXPECT_FALSE(other->failed());
  EXPECT_EQ(other->time(), 0.0);
}

// An integration that needs more steps than max_steps_per_second allows is stopped as stalled:
// here the free arm falls onto its stops under a needlessly tight error control.
TEST(RobotSimulationBudgetTest, IntegratorThatCrawlsIsStalled) {
  SimulationConfig c;
  c.integrator = "RungeKuttaMerson";
  c.servo = false;
  c.accuracy = 1e-10;
  c.setpoint_rate_hz = 1.0;
  c.max_steps_per_second = 100.0;
  auto robot = SimulatedRobot::Create(Puma(), c, PumaConfiguration(ToolDown({0.22, 0.22, 0.45})));
  const auto t0 = std::chrono::steady_clock::now();
  const MotionResult r = robot->Advance(30.0);
  std::printf("%s (%.3f s wall, %lld steps)\n", r.reason.c_str(), Seconds(t0), robot->num_steps());
  EXPECT_EQ(r.status, MotionStatus::kStalled);
  EXPECT_THAT(r.reason, HasSubstr("steps in a 1 s set-point interval and got only to t = "));
  EXPECT_TRUE(robot->failed());
  EXPECT_EQ(robot->failure_status(), MotionStatus::kStalled);
  EXPECT_LT(robot->time(), 30.0);
  EXPECT_EQ(robot->Advance(0.1).status, MotionStatus::kStalled);
}

TEST(RobotSimulationBudgetTest, BudgetsRoundTripAndAreValidated) {
  SimulationConfig c;
  c.move_time_factor = 2.5;
  c.move_time_margin = 0.25;
  c.max_slowdowns = 7;
  c.time_budget = 120.0;
  c.max_steps_per_second = 5e4;
  const std::string yaml = core::SaveYamlString(c);
  const SimulationConfig d = core::LoadYamlString<SimulationConfig>(yaml, "sim.yaml");
  EXPECT_EQ(core::SaveYamlString(d), yaml);
  EXPECT_EQ(d.max_slowdowns, 7);
  EXPECT_EQ(d.time_budget, 120.0);
  try {
    core::LoadYamlString<SimulationConfig>("move_time_factor: 0.5\n", "sim.yaml");
    FAIL() << "a factor below 1 was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("sim.yaml:1:19: move_time_factor"));
  }
  SimulationConfig bad;
  bad.time_budget = 0.0;
  try {
    SimulatedRobot::Create(Puma(), bad);
    FAIL() << "a zero time budget was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("time_budget: expected a positive number; got 0"));
  }
  bad = {};
  bad.max_slowdowns = -1;
  EXPECT_THROW(SimulatedRobot::Create(Puma(), bad), ConfigError);
}

}  // namespace
}  // namespace rpd::robot
