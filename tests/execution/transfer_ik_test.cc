// The arm configuration of a transfer (internal::TransferIk): near a wrist limit, the IK solution
// nearest the current configuration cannot follow the depart that comes after the release (joint
// 5 reaches its upper limit on the way up), while another closed-form solution can. Checked
// independently: the chosen configuration's straight line, sampled every 5 mm and solved from
// the sample before, stays in one configuration (each sample's tool pose by forward kinematics
// on the line, no joint turning more than 0.5 rad between samples: a jump to another configuration
// turns a joint by about pi).

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "framework/execution/backend.h"
#include "framework/robot/inverse_kinematics.h"
#include "framework/robot/robot_model.h"

namespace rpd::execution::internal {
namespace {

const robot::RobotModel& Puma() {
  static const robot::RobotModel m =
      robot::LoadRobotModel(std::string(RPD_SOURCE_DIR) + "/robots/puma260/puma260.urdf");
  return m;
}

// every 5 mm from q along the vertical line from p0 to p1, tool down at `yaw`
bool ContinuousLine(const Eigen::VectorXd& q0, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                    double yaw) {
  const robot::RobotModel& m = Puma();
  Eigen::VectorXd q = q0;
  const int n = std::max(1, int(std::ceil((p1 - p0).norm() / 0.005)));
  for (int i = 1; i <= n; ++i) {
    const Eigen::Vector3d p = p0 + (p1 - p0) * (double(i) / n);
    const robot::IkResult ik = robot::SolveIk(m, IsometryOf(world::Pose::ToolDown(p, yaw)), q);
    if (!ik.ok() || (ik.q - q).cwiseAbs().maxCoeff() > 0.5) return false;
    // on the line: the solution's tool is where the sample is
    if ((m.chain.CalcToolPose(ik.q).translation() - p).norm() > 1e-6) return false;
    q = ik.q;
  }
  return true;
}

TEST(TransferIkTest, ChoosesAConfigurationThatFollowsTheDepart) {
  const robot::RobotModel& m = Puma();
  ASSERT_EQ(m.ik_solver, robot::IkSolverKind::kClosedFormSphericalWrist);
  int nearest_fails = 0, chosen_follows = 0, unchanged = 0;
  // release points near the base, where departing upward bends the wrist towards its limit
  for (double x = -0.12; x <= 0.30 + 1e-9; x += 0.03) {
    for (double y = 0.05; y <= 0.30 + 1e-9; y += 0.025) {
      for (double yaw : {0.0, std::numbers::pi / 2}) {
        const Eigen::Vector3d above(x, y, 0.48), release(x, y, 0.44), depart(x, y, 0.60);
        const Eigen::Isometry3d X = IsometryOf(world::Pose::ToolDown(above, yaw));
        const std::vector<world::Pose> lines = {world::Pose::ToolDown(release, yaw),
                                                world::Pose::ToolDown(depart, yaw)};
        const robot::IkResult nearest = robot::SolveIk(m, X, m.home);
        if (!nearest.ok()) continue;
        const robot::IkResult chosen = TransferIk(m, X, m.home, lines);
        ASSERT_TRUE(chosen.ok());
        // the chosen configuration reaches the transfer's target
        EXPECT_LT((m.chain.CalcToolPose(chosen.q).translation() - above).norm(), 1e-6);
        const bool nearest_ok = ContinuousLine(nearest.q, above, release, yaw) &&
                                ContinuousLine(nearest.q, above, depart, yaw);
        if (nearest_ok) {
          // nothing to change: the nearest solution is kept
          if ((chosen.q - nearest.q).cwiseAbs().maxCoeff() < 1e-9) ++unchanged;
          continue;
        }
        ++nearest_fails;
        // the release then the depart, from the chosen configuration
        if ((chosen.q - nearest.q).cwiseAbs().maxCoeff() > 1e-9 &&
            ContinuousLine(chosen.q, above, release, yaw)) {
          Eigen::VectorXd q = chosen.q;
          const robot::IkResult at_release =
              robot::SolveIk(m, IsometryOf(world::Pose::ToolDown(release, yaw)), q);
          if (at_release.ok() && ContinuousLine(at_release.q, release, depart, yaw)) {
            ++chosen_follows;
          }
        }
      }
    }
  }
  std::cout << "nearest solution kept " << unchanged << " times; it could not follow the lines "
            << nearest_fails << " times, the chosen one could " << chosen_follows << " times\n";
  EXPECT_GT(unchanged, 0);
  ASSERT_GT(nearest_fails, 0) << "no grid point near a wrist limit: the test lost its subject";
  EXPECT_GT(chosen_follows, 0);
}

TEST(TransferIkTest, WithoutLinesOrANumericSolverItIsTheNearestSolution) {
  robot::RobotModel m = Puma();
  const Eigen::Isometry3d X =
      IsometryOf(world::Pose::ToolDown(Eigen::Vector3d(0.2, 0.1, 0.5), 0.3));
  const robot::IkResult nearest = robot::SolveIk(m, X, m.home);
  ASSERT_TRUE(nearest.ok());
  EXPECT_EQ(TransferIk(m, X, m.home, {}).q, nearest.q);
  m.ik_solver = robot::IkSolverKind::kNumeric;
  const std::vector<world::Pose> lines = {
      world::Pose::ToolDown(Eigen::Vector3d(0.2, 0.1, 0.45), 0.3)};
  EXPECT_EQ(TransferIk(m, X, m.home, lines).q, robot::SolveIk(m, X, m.home).q);
}

}  // namespace
}  // namespace rpd::execution::internal
