// Every location the seed uses (its Figures 8, 10 and 13, millimetres in the base frame) is
// reachable by the PUMA 260 description with the tool pointing down, within the joint limits and
// with margin, and so is the point 50 mm above each (approach / depart): what
// robots/puma260/README.md claims, at least 40 deg to every joint limit (the worst is joint 4 at
// q4 = 0, exactly 40 deg from its upper limit) and the Jacobian's smallest singular value >= 0.04
// (the worst is 0.041, at (-68, 240, 530) + 50 mm).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <Eigen/SVD>

#include "framework/robot/inverse_kinematics.h"
#include "framework/robot/robot_model.h"
#include "tests/robot/test_support.h"

namespace rpd::robot {
namespace {

constexpr double kDeg = M_PI / 180.0;

// the smallest distance of q to a joint limit, rad
double LimitMargin(const KinematicChain& chain, const Eigen::VectorXd& q) {
  double margin = 1e9;
  for (int i = 0; i < chain.num_joints(); ++i) {
    margin = std::min({margin, q[i] - chain.joint(i).lower, chain.joint(i).upper - q[i]});
  }
  return margin;
}

TEST(RobotPuma260WorkspaceTest, SeedLocationsAreReachableWithTheToolPointingDown) {
  const RobotModel m = LoadRobotModel(testing::PumaUrdf());
  const double seed_mm[][3] = {{220, 223, 429}, {220, 92, 378},  {220, 223, 402}, {-68, 240, 530},
                               {-70, 180, 530}, {-72, 170, 530}, {307, 65, 460},  {225, 205, 460},
                               {220, 225, 460}, {125, 245, 460}};
  double worst_margin = 1e9, worst_sigma = 1e9;
  for (const auto& p : seed_mm) {
    for (double above : {0.0, 0.05}) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = Eigen::Vector3d(p[0], p[1], p[2]) / 1000.0 + Eigen::Vector3d(0, 0, above);
      // tool z down; any yaw about the vertical will do for a parallel-jaw grasp: try 8
      double best_margin = -1.0, best_sigma = 0.0, best_elbow = 0.0;
      for (int k = 0; k < 8; ++k) {
        X.linear() = (Eigen::AngleAxisd(k * M_PI / 4, Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
        for (const Eigen::VectorXd& q :
             SolveClosedFormIkAll(m.chain, X, Eigen::VectorXd::Zero(6))) {
          const double margin = LimitMargin(m.chain, q);
          // distance from the elbow singularity: the forearm is straight at θ3 = -π/2 - atan(...)
          Eigen::JacobiSVD<Eigen::MatrixXd> svd(m.chain.CalcJacobian(q));
          const double sigma = svd.singularValues().minCoeff();
          if (margin > best_margin) {
            best_margin = margin;
            best_sigma = sigma;
            best_elbow = q[2];
          }
        }
      }
      std::printf(
          "(%4.0f, %4.0f, %4.0f) mm +%2.0f mm: limit margin %.4f deg, min singular value "
          "%.4f, theta3 %.1f deg\n",
          p[0], p[1], p[2], above * 1000, best_margin / kDeg, best_sigma, best_elbow / kDeg);
      EXPECT_GE(best_margin, 40.0 * kDeg - 1e-9)
          << p[0] << " " << p[1] << " " << p[2] << " +" << above;
      EXPECT_GE(best_sigma, 0.04) << p[0] << " " << p[1] << " " << p[2] << " +" << above;
      worst_margin = std::min(worst_margin, best_margin);
      worst_sigma = std::min(worst_sigma, best_sigma);
    }
  }
  std::printf("worst: limit margin %.6f deg, min singular value %.4f\n", worst_margin / kDeg,
              worst_sigma);
}

}  // namespace
}  // namespace rpd::robot
