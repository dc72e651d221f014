#include "framework/robot/robot_info.h"

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <Eigen/Geometry>

namespace rpd::robot {

namespace {
constexpr double kDeg = 180.0 / 3.14159265358979323846;
}

std::string DescribeRobot(const RobotModel& model) {
  const KinematicChain& chain = model.chain;
  std::string out;
  out += fmt::format("robot: {} ({})\n", model.name, model.source);
  out += fmt::format("chain: {} -> {}, {} joints\n", chain.base_link(), chain.tool_link(),
                     chain.num_joints());
  out += fmt::format("{:<3} {:<14} {:<10} {:>12} {:>12} {:>10} {:>10} {:>9}\n", "#", "joint",
                     "type", "lower", "upper", "velocity", "damping", "mass_kg");
  double total_mass = 0.0;
  for (int i = 0; i < chain.num_joints(); ++i) {
    const ChainJoint& j = chain.joint(i);
    const bool revolute = j.type == JointType::kRevolute;
    auto limit = [&](double v) {
      if (!std::isfinite(v)) return std::string("none");
      return revolute ? fmt::format("{:.4f} rad", v) : fmt::format("{:.4f} m", v);
    };
    const double mass = chain.bodies()[i].mass;
    total_mass += mass;
    out += fmt::format("{:<3} {:<14} {:<10} {:>12} {:>12} {:>10.3g} {:>10.3g} {:>9.4f}\n", i + 1,
                       j.name, revolute ? (j.continuous ? "continuous" : "revolute") : "prismatic",
                       limit(j.lower), limit(j.upper), j.velocity_limit, j.damping, mass);
    if (revolute && std::isfinite(j.lower)) {
      out += fmt::format("{:<3} {:<14} {:<10} {:>8.1f} deg {:>8.1f} deg\n", "", "", "",
                         j.lower * kDeg, j.upper * kDeg);
    }
  }
  out +=
      fmt::format("moving mass: {:.4f} kg (fixed links and gripper jaws folded in)\n", total_mass);
  const Eigen::Isometry3d X = chain.CalcToolPose(Eigen::VectorXd::Zero(chain.num_joints()));
  const Eigen::Vector3d p = X.translation();
  // roll-pitch-yaw as in URDF: R = Rz(yaw) Ry(pitch) Rx(roll)
  const Eigen::Vector3d ypr = X.linear().eulerAngles(2, 1, 0);
  const Eigen::Quaterniond q(X.linear());
  out += fmt::format(
      "tool pose at q = 0: position ({:.4f}, {:.4f}, {:.4f}) m, rpy ({:.2f}, {:.2f}, {:.2f}) deg, "
      "quaternion (w {:.6f}, x {:.6f}, y {:.6f}, z {:.6f})\n",
      p.x(), p.y(), p.z(), ypr[2] * kDeg, ypr[1] * kDeg, ypr[0] * kDeg, q.w(), q.x(), q.y(), q.z());
  std::vector<std::string> home;
  for (int i = 0; i < model.home.size(); ++i) {
    home.push_back(fmt::format("{:.4f}", model.home[i]));
  }
  const Eigen::Vector3d p_home = chain.CalcToolPose(model.home).translation();
  out += fmt::format(
      "home configuration: ({}) (rad / m, <rpd:home>; default zeros), tool at ({:.4f}, {:.4f}, "
      "{:.4f}) m\n",
      fmt::join(home, ", "), p_home.x(), p_home.y(), p_home.z());
  out += fmt::format(
      "estimated reach: {:.4f} m (largest shoulder-to-tool distance over 4096 sampled "
      "configurations)\n",
      chain.EstimateReach());
  out += fmt::format("inverse kinematics: {}\n",
                     model.ik_solver == IkSolverKind::kClosedFormSphericalWrist
                         ? "closed form (spherical wrist, up to 8 branches)"
                         : "numeric (NLopt L-BFGS, joint limits as bounds)");
  if (model.gripper) {
    const GripperParams& g = *model.gripper;
    out += fmt::format(
        "gripper: jaws [{}], width {:.4f}..{:.4f} m at {:.3f} m/s, encoder counts = {:.0f} + "
        "{:.0f} * width (open {:.0f})\n",
        fmt::join(g.jaw_joints, ", "), g.min_width, g.max_width, g.speed, g.counts_offset,
        g.counts_per_metre, g.CountsFromWidth(g.max_width));
  } else {
    out += "gripper: none\n";
  }
  for (const std::string& w : model.warnings) out += "warning: " + w + "\n";
  return out;
}

}  // namespace rpd::robot
