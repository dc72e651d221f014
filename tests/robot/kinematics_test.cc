#include <cmath>

#include <gtest/gtest.h>

#include "framework/robot/kinematic_chain.h"
#include "framework/robot/robot_model.h"
#include "tests/robot/test_support.h"

namespace rpd::robot {
namespace {

using testing::Arm4Urdf;
using testing::PumaUrdf;
using testing::RandomConfiguration;
using testing::TestSeed;

TEST(RobotKinematicsTest, PumaZeroPoseMatchesTheDhTable) {
  const RobotModel m = LoadRobotModel(PumaUrdf());
  ASSERT_EQ(m.chain.num_joints(), 6);
  const Eigen::Isometry3d X_WT = m.chain.CalcToolPose(Eigen::VectorXd::Zero(6));
  // flange at (8, 5, 23.5) in, the tool 15 mm further along the flange normal (up at q = 0)
  EXPECT_NEAR((X_WT.translation() - Eigen::Vector3d(0.2032, 0.1270, 0.5969 + 0.015)).norm(), 0.0,
              1e-12);
  EXPECT_NEAR((X_WT.linear() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
}

void ExpectJacobianMatchesFiniteDifferences(const KinematicChain& chain, std::uint64_t seed) {
  core::RandomGenerator rng(seed);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(chain, rng, 1e-3);
    const Eigen::MatrixXd J = chain.CalcJacobian(q);
    const Eigen::Isometry3d X = chain.CalcToolPose(q);
    const double h = 1e-7;
    for (int i = 0; i < chain.num_joints(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d Xp = chain.CalcToolPose(qp), Xm = chain.CalcToolPose(qm);
      const Eigen::Vector3d v = (Xp.translation() - Xm.translation()) / (2 * h);
      const Eigen::Vector3d w = RotationError(Xp.linear(), Xm.linear()) / (2 * h);
      EXPECT_NEAR((J.col(i).tail<3>() - v).norm(), 0.0, 1e-6) << "joint " << i;
      EXPECT_NEAR((J.col(i).head<3>() - w).norm(), 0.0, 1e-6) << "joint " << i;
    }
    (void)X;
  }
}

TEST(RobotKinematicsTest, JacobianMatchesFiniteDifferences) {
  const std::uint64_t seed = TestSeed(11);
  ExpectJacobianMatchesFiniteDifferences(LoadRobotModel(PumaUrdf()).chain, seed);
  ExpectJacobianMatchesFiniteDifferences(LoadRobotModel(Arm4Urdf()).chain, seed);
}

// gravity compensation is the gradient of the potential energy sum(m g z_com)
void ExpectGravityIsPotentialGradient(const KinematicChain& chain, std::uint64_t seed) {
  core::RandomGenerator rng(seed);
  const Eigen::Vector3d g(0, 0, -9.81);
  auto potential = [&](const Eigen::VectorXd& q) {
    std::vector<Eigen::Isometry3d> X;
    chain.CalcBodyPoses(q, &X);
    double v = 0.0;
    for (int i = 0; i < chain.num_joints(); ++i) {
      v -= chain.bodies()[i].mass * g.dot(X[i] * chain.bodies()[i].p_BCm);
    }
    return v;
  };
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(chain, rng, 1e-3);
    const Eigen::VectorXd tau = chain.CalcGravityCompensation(q, g);
    for (int i = 0; i < chain.num_joints(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += 1e-6;
      qm[i] -= 1e-6;
      EXPECT_NEAR(tau[i], (potential(qp) - potential(qm)) / 2e-6, 1e-6) << "joint " << i;
    }
  }
}

TEST(RobotKinematicsTest, GravityCompensationIsThePotentialGradient) {
  const std::uint64_t seed = TestSeed(12);
  ExpectGravityIsPotentialGradient(LoadRobotModel(PumaUrdf()).chain, seed);
  ExpectGravityIsPotentialGradient(LoadRobotModel(Arm4Urdf()).chain, seed);
}

TEST(RobotKinematicsTest, PayloadAddsToGravityCompensation) {
  const KinematicChain chain = LoadRobotModel(PumaUrdf()).chain;
  Eigen::VectorXd q(6);
  q << 0.3, 0.5, -1.2, 0.2, 0.7, -0.4;
  Inertial payload;
  payload.mass = 0.4;
  payload.p_BCm = Eigen::Vector3d(0, 0, 0.02);
  const Eigen::Vector3d g(0, 0, -9.81);
  const Eigen::VectorXd d =
      chain.CalcGravityCompensation(q, g, payload) - chain.CalcGravityCompensation(q, g);
  // the payload's share equals Jᵀ of its weight at its centre of mass
  Eigen::Isometry3d X_WT;
  Eigen::MatrixXd J;
  chain.CalcToolPoseAndJacobian(q, &X_WT, &J);
  const Eigen::Vector3d c = X_WT * payload.p_BCm;
  Eigen::VectorXd expected(6);
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d w = J.col(i).head<3>();
    const Eigen::Vector3d v_c = J.col(i).tail<3>() + w.cross(c - X_WT.translation());
    expected[i] = -v_c.dot(payload.mass * g);
  }
  EXPECT_NEAR((d - expected).norm(), 0.0, 1e-12);
}

TEST(RobotKinematicsTest, CombineAndTransformInertials) {
  Inertial a;
  a.mass = 1.0;
  a.p_BCm = Eigen::Vector3d(1, 0, 0);
  Inertial b = a;
  b.p_BCm = Eigen::Vector3d(-1, 0, 0);
  const Inertial c = CombineInertials(a, b);
  EXPECT_DOUBLE_EQ(c.mass, 2.0);
  EXPECT_NEAR(c.p_BCm.norm(), 0.0, 1e-15);
  // two point masses at ±1 on x: inertia 2 about y and z, 0 about x
  EXPECT_NEAR(c.I_Cm_B(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(c.I_Cm_B(1, 1), 2.0, 1e-15);
  EXPECT_NEAR(c.I_Cm_B(2, 2), 2.0, 1e-15);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Inertial r = TransformInertial(c, X);
  EXPECT_NEAR(r.I_Cm_B(0, 0), 2.0, 1e-12);
  EXPECT_NEAR(r.I_Cm_B(1, 1), 0.0, 1e-12);
}

TEST(RobotKinematicsTest, ReachEstimate) {
  const KinematicChain chain = LoadRobotModel(PumaUrdf()).chain;
  // bounded by the stretched arm: shoulder-to-wrist 406.4 mm in the arm plane with the 127 mm
  // lateral offset, plus the wrist-to-tool 78.5 mm pointing the same way
  const double bound = std::hypot(0.4064, 0.127) + 0.0785;
  EXPECT_LE(chain.EstimateReach(), bound + 1e-12);
  EXPECT_GT(chain.EstimateReach(), 0.97 * bound);
}

}  // namespace
}  // namespace rpd::robot
