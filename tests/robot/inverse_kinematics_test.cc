#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/robot/inverse_kinematics.h"
#include "framework/robot/robot_model.h"
#include "tests/robot/test_support.h"

namespace rpd::robot {
namespace {

using testing::Arm4Urdf;
using ::testing::HasSubstr;
using testing::PumaUrdf;
using testing::RandomConfiguration;
using testing::TestSeed;

double PoseDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm() + RotationError(a.linear(), b.linear()).norm();
}

TEST(RobotInverseKinematicsTest, ClosedFormRoundTripsAndContainsTheOriginal) {
  const RobotModel m = LoadRobotModel(PumaUrdf());
  ASSERT_TRUE(HasSphericalWristStructure(m.chain));
  core::RandomGenerator rng(TestSeed(21));
  int total_branches = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(m.chain, rng, 0.05);
    const Eigen::Isometry3d X = m.chain.CalcToolPose(q);
    const auto all = SolveClosedFormIkAll(m.chain, X, q);
    ASSERT_FALSE(all.empty()) << q.transpose();
    total_branches += static_cast<int>(all.size());
    EXPECT_LE(all.size(), 8u);
    for (const auto& s : all) {
      EXPECT_LT(PoseDistance(m.chain.CalcToolPose(s), X), 1e-9);
      EXPECT_TRUE(m.chain.WithinLimits(s));
    }
    // seeded with the original configuration, the nearest branch is the original (a wrist flip
    // or another turn of θ4/θ6 would be farther away)
    EXPECT_LT((all.front() - q).norm(), 1e-7) << q.transpose();
    const IkResult r = SolveClosedFormIk(m.chain, X, q);
    ASSERT_TRUE(r.ok()) << r.reason;
    EXPECT_LT((r.q - q).norm(), 1e-7);
  }
  // most random poses have several branches within the limits
  EXPECT_GT(total_branches, 2 * 300);
}

TEST(RobotInverseKinematicsTest, ClosedFormFindsAllEightBranchesAwayFromLimits) {
  // with the limits opened to several turns every pose of general position has 8 branches
  RobotModel m = LoadRobotModel(PumaUrdf());
  std::vector<ChainJoint> joints = m.chain.joints();
  for (ChainJoint& j : joints) {
    j.lower = -20.0;
    j.upper = 20.0;
  }
  const KinematicChain open(m.chain.base_link(), joints, m.chain.bodies(), m.chain.X_LT(),
                            m.chain.tool_link());
  Eigen::VectorXd q(6);
  q << 0.4, 0.6, -1.1, 0.5, 0.8, -0.3;
  const auto all = SolveClosedFormIkAll(open, open.CalcToolPose(q), q);
  EXPECT_EQ(all.size(), 8u);
}

TEST(RobotInverseKinematicsTest, NumericAgreesWithClosedFormOnThePuma) {
  const RobotModel m = LoadRobotModel(PumaUrdf());
  core::RandomGenerator rng(TestSeed(22));
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(m.chain, rng, 0.05);
    const Eigen::Isometry3d X = m.chain.CalcToolPose(q);
    // seed near the solution: the numeric solver converges to the same branch
    Eigen::VectorXd seed = q;
    for (int i = 0; i < 6; ++i) seed[i] += core::Uniform(rng, -0.1, 0.1);
    const IkResult num = SolveNumericIk(m.chain, X, seed);
    ASSERT_TRUE(num.ok()) << num.reason;
    EXPECT_LT(PoseDistance(m.chain.CalcToolPose(num.q), X), 1e-6);
    const IkResult cf = SolveClosedFormIk(m.chain, X, num.q);
    ASSERT_TRUE(cf.ok()) << cf.reason;
    EXPECT_LT((cf.q - num.q).norm(), 1e-5);
  }
}

TEST(RobotInverseKinematicsTest, NumericFromFarSeedsStillSolves) {
  const RobotModel m = LoadRobotModel(PumaUrdf());
  core::RandomGenerator rng(TestSeed(23));
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(m.chain, rng, 0.1);
    const Eigen::Isometry3d X = m.chain.CalcToolPose(q);
    const IkResult num = SolveNumericIk(m.chain, X, Eigen::VectorXd::Zero(6));
    ASSERT_TRUE(num.ok()) << num.reason;
    EXPECT_LT(PoseDistance(m.chain.CalcToolPose(num.q), X), 1e-6);
  }
}

TEST(RobotInverseKinematicsTest, UnreachablePosesAreReported) {
  const RobotModel m = LoadRobotModel(PumaUrdf());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.8, 0.2, 0.4);  // beyond the 0.49 m reach
  const IkResult cf = SolveClosedFormIk(m.chain, X, Eigen::VectorXd::Zero(6));
  EXPECT_EQ(cf.status, IkStatus::kUnreachable);
  EXPECT_THAT(cf.reason, HasSubstr("outside the arm's reach"));
  const IkResult num = SolveNumericIk(m.chain, X, Eigen::VectorXd::Zero(6));
  EXPECT_EQ(num.status, IkStatus::kUnreachable);
  EXPECT_THAT(num.reason, HasSubstr("no configuration within the joint limits reaches the target"));
  EXPECT_GT(num.position_error, 0.1);
  const IkResult via_model = SolveIk(m, X, Eigen::VectorXd::Zero(6));
  EXPECT_FALSE(via_model.ok());
}

TEST(RobotInverseKinematicsTest, PosesReachableOnlyOutsideTheLimitsAreReported) {
  const RobotModel m = LoadRobotModel(PumaUrdf());
  // a pose with every geometric solution outside a narrowed θ1 range
  std::vector<ChainJoint> joints = m.chain.joints();
  joints[0].lower = -0.1;
  joints[0].upper = 0.1;
  const KinematicChain narrow(m.chain.base_link(), joints, m.chain.bodies(), m.chain.X_LT(),
                              m.chain.tool_link());
  Eigen::VectorXd q(6);
  q << 1.5, 0.6, -1.1, 0.5, 0.8, -0.3;
  const IkResult r = SolveClosedFormIk(narrow, m.chain.CalcToolPose(q), q);
  EXPECT_EQ(r.status, IkStatus::kOutsideJointLimits);
  EXPECT_THAT(r.reason, HasSubstr("none within the joint limits (limiting: 'joint1'"));
}

TEST(RobotInverseKinematicsTest, SecondArmPositionIk) {
  const RobotModel m = LoadRobotModel(Arm4Urdf());
  EXPECT_FALSE(HasSphericalWristStructure(m.chain));
  core::RandomGenerator rng(TestSeed(24));
  IkOptions options;
  options.task = IkTask::kPosition;
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(m.chain, rng, 0.02);
    const Eigen::Isometry3d X = m.chain.CalcToolPose(q);
    const IkResult r = SolveIk(m, X, m.chain.Clamp(Eigen::VectorXd::Zero(4)), options);
    ASSERT_TRUE(r.ok()) << r.reason;
    EXPECT_LT((m.chain.CalcToolPose(r.q).translation() - X.translation()).norm(), 1e-6);
    EXPECT_TRUE(m.chain.WithinLimits(r.q));
  }
}

TEST(RobotInverseKinematicsTest, ObjectiveGradientMatchesFiniteDifferences) {
  const RobotModel m = LoadRobotModel(Arm4Urdf());
  core::RandomGenerator rng(TestSeed(25));
  const Eigen::Isometry3d target = m.chain.CalcToolPose(RandomConfiguration(m.chain, rng));
  for (IkTask task : {IkTask::kPose, IkTask::kPositionAndAxis, IkTask::kPosition}) {
    const Eigen::VectorXd q = RandomConfiguration(m.chain, rng, 0.01);
    Eigen::VectorXd g;
    internal::IkObjective(m.chain, target, task, 0.1, q, &g);
    for (int i = 0; i < 4; ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += 1e-6;
      qm[i] -= 1e-6;
      const double fd = (internal::IkObjective(m.chain, target, task, 0.1, qp, nullptr) -
                         internal::IkObjective(m.chain, target, task, 0.1, qm, nullptr)) /
                        2e-6;
      EXPECT_NEAR(g[i], fd, 1e-7) << "task " << static_cast<int>(task) << " joint " << i;
    }
  }
}

}  // namespace
}  // namespace rpd::robot
