#include "framework/robot/kinematic_chain.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::robot {

namespace {

// the motion of joint i at coordinate q, as a transform from the joint frame to the body frame
Eigen::Isometry3d JointMotion(const ChainJoint& j, double q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (j.type == JointType::kRevolute) {
    X.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
  } else {
    X.translation() = q * j.axis;
  }
  return X;
}

}  // namespace

Inertial CombineInertials(const Inertial& a, const Inertial& b) {
  Inertial out;
  out.mass = a.mass + b.mass;
  if (out.mass <= 0.0) return out;
  out.p_BCm = (a.mass * a.p_BCm + b.mass * b.p_BCm) / out.mass;
  // parallel-axis shift of each part to the common centre of mass
  auto shifted = [&](const Inertial& part) {
    const Eigen::Vector3d d = part.p_BCm - out.p_BCm;
    return Eigen::Matrix3d(part.I_Cm_B +
                           part.mass *
                               (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  out.I_Cm_B = shifted(a) + shifted(b);
  return out;
}

Inertial TransformInertial(const Inertial& in, const Eigen::Isometry3d& X_BC) {
  Inertial out;
  out.mass = in.mass;
  out.p_BCm = X_BC * in.p_BCm;
  out.I_Cm_B = X_BC.linear() * in.I_Cm_B * X_BC.linear().transpose();
  return out;
}

Eigen::Matrix3d InertiaAboutOrigin(const Inertial& in) {
  const Eigen::Vector3d& c = in.p_BCm;
  return in.I_Cm_B + in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

KinematicChain::KinematicChain(std::string base_link, std::vector<ChainJoint> joints,
                               std::vector<Inertial> bodies, Eigen::Isometry3d X_LT,
                               std::string tool_link)
    : base_link_(std::move(base_link)),
      tool_link_(std::move(tool_link)),
      joints_(std::move(joints)),
      bodies_(std::move(bodies)),
      X_LT_(X_LT) {
  if (joints_.empty()) throw DataError("kinematic chain: no moving joint");
  if (joints_.size() != bodies_.size()) {
    throw DataError(
        fmt::format("kinematic chain: {} joints but {} bodies", joints_.size(), bodies_.size()));
  }
  for (size_t i = 0; i < joints_.size(); ++i) {
    const ChainJoint& j = joints_[i];
    if (std::abs(j.axis.norm() - 1.0) > 1e-9) {
      throw DataError(
          fmt::format("joint '{}': axis is not a unit vector (norm {})", j.name, j.axis.norm()));
    }
    if (!(j.lower <= j.upper)) {
      throw DataError(
          fmt::format("joint '{}': lower limit {} above upper limit {}", j.name, j.lower, j.upper));
    }
    if (!(bodies_[i].mass > 0.0)) {
      throw DataError(fmt::format("joint '{}': the body it moves has mass {} (expected > 0)",
                                  j.name, bodies_[i].mass));
    }
  }
}

Eigen::VectorXd KinematicChain::lower_limits() const {
  Eigen::VectorXd v(num_joints());
  for (int i = 0; i < num_joints(); ++i) v[i] = joints_[i].lower;
  return v;
}

Eigen::VectorXd KinematicChain::upper_limits() const {
  Eigen::VectorXd v(num_joints());
  for (int i = 0; i < num_joints(); ++i) v[i] = joints_[i].upper;
  return v;
}

Eigen::VectorXd KinematicChain::velocity_limits() const {
  Eigen::VectorXd v(num_joints());
  for (int i = 0; i < num_joints(); ++i) v[i] = joints_[i].velocity_limit;
  return v;
}

bool KinematicChain::WithinLimits(const Eigen::VectorXd& q, double tol) const {
  if (q.size() != num_joints()) return false;
  for (int i = 0; i < num_joints(); ++i) {
    if (!(q[i] >= joints_[i].lower - tol && q[i] <= joints_[i].upper + tol)) return false;
  }
  return true;
}

Eigen::VectorXd KinematicChain::Clamp(const Eigen::VectorXd& q) const {
  Eigen::VectorXd out = q;
  for (int i = 0; i < num_joints(); ++i) {
    out[i] = std::min(std::max(out[i], joints_[i].lower), joints_[i].upper);
  }
  return out;
}

void KinematicChain::CalcBodyPoses(const Eigen::VectorXd& q,
                                   std::vector<Eigen::Isometry3d>* X_WB) const {
  RPD_DEMAND(q.size() == num_joints(), "configuration size differs from the number of joints");
  X_WB->resize(joints_.size());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (size_t i = 0; i < joints_.size(); ++i) {
    X = X * joints_[i].X_PJ * JointMotion(joints_[i], q[i]);
    (*X_WB)[i] = X;
  }
}

Eigen::Isometry3d KinematicChain::CalcToolPose(const Eigen::VectorXd& q) const {
  RPD_DEMAND(q.size() == num_joints(), "configuration size differs from the number of joints");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (size_t i = 0; i < joints_.size(); ++i) {
    X = X * joints_[i].X_PJ * JointMotion(joints_[i], q[i]);
  }
  return X * X_LT_;
}

void KinematicChain::CalcToolPoseAndJacobian(const Eigen::VectorXd& q, Eigen::Isometry3d* X_WT,
                                             Eigen::MatrixXd* J) const {
  RPD_DEMAND(q.size() == num_joints(), "configuration size differs from the number of joints");
  const int n = num_joints();
  // joint axes and origins in the world (the joint frame's origin lies on the axis)
  Eigen::Matrix<double, 3, Eigen::Dynamic> axes(3, n), origins(3, n);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    X = X * joints_[i].X_PJ;
    axes.col(i) = X.linear() * joints_[i].axis;
    origins.col(i) = X.translation();
    X = X * JointMotion(joints_[i], q[i]);
  }
  *X_WT = X * X_LT_;
  const Eigen::Vector3d p_WT = X_WT->translation();
  J->resize(6, n);
  for (int i = 0; i < n; ++i) {
    if (joints_[i].type == JointType::kRevolute) {
      J->col(i).head<3>() = axes.col(i);
      J->col(i).tail<3>() = axes.col(i).cross(p_WT - origins.col(i));
    } else {
      J->col(i).head<3>().setZero();
      J->col(i).tail<3>() = axes.col(i);
    }
  }
}

Eigen::MatrixXd KinematicChain::CalcJacobian(const Eigen::VectorXd& q) const {
  Eigen::Isometry3d X_WT;
  Eigen::MatrixXd J;
  CalcToolPoseAndJacobian(q, &X_WT, &J);
  return J;
}

Eigen::VectorXd KinematicChain::CalcGravityCompensation(const Eigen::VectorXd& q,
                                                        const Eigen::Vector3d& g_W,
                                                        const Inertial& payload) const {
  RPD_DEMAND(q.size() == num_joints(), "configuration size differs from the number of joints");
  const int n = num_joints();
  std::vector<Eigen::Vector3d> axes(n), origins(n), com(n);
  std::vector<double> mass(n);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    X = X * joints_[i].X_PJ;
    axes[i] = X.linear() * joints_[i].axis;
    origins[i] = X.translation();
    X = X * JointMotion(joints_[i], q[i]);
    com[i] = X * bodies_[i].p_BCm;
    mass[i] = bodies_[i].mass;
  }
  if (payload.mass > 0.0) {
    const Eigen::Vector3d c_payload = X * (X_LT_ * payload.p_BCm);
    const double m = mass[n - 1] + payload.mass;
    com[n - 1] = (mass[n - 1] * com[n - 1] + payload.mass * c_payload) / m;
    mass[n - 1] = m;
  }
  // accumulate outboard mass and first moment from the tip inwards
  Eigen::VectorXd tau(n);
  double m_out = 0.0;
  Eigen::Vector3d mc_out = Eigen::Vector3d::Zero();
  for (int i = n - 1; i >= 0; --i) {
    m_out += mass[i];
    mc_out += mass[i] * com[i];
    if (joints_[i].type == JointType::kRevolute) {
      const Eigen::Vector3d r = mc_out - m_out * origins[i];  // m_out * (c_out - o_i)
      tau[i] = -axes[i].dot(r.cross(g_W));
    } else {
      tau[i] = -m_out * axes[i].dot(g_W);
    }
  }
  return tau;
}

Eigen::VectorXd KinematicChain::CalcMassMatrixDiagonal(const Eigen::VectorXd& q) const {
  RPD_DEMAND(q.size() == num_joints(), "configuration size differs from the number of joints");
  const int n = num_joints();
  std::vector<Eigen::Vector3d> axes(n), origins(n), com(n);
  std::vector<Eigen::Matrix3d> inertia_W(n);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    X = X * joints_[i].X_PJ;
    axes[i] = X.linear() * joints_[i].axis;
    origins[i] = X.translation();
    X = X * JointMotion(joints_[i], q[i]);
    com[i] = X * bodies_[i].p_BCm;
    inertia_W[i] = X.linear() * bodies_[i].I_Cm_B * X.linear().transpose();
  }
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    for (int k = i; k < n; ++k) {
      if (joints_[i].type == JointType::kRevolute) {
        const Eigen::Vector3d v = axes[i].cross(com[k] - origins[i]);
        d[i] += bodies_[k].mass * v.squaredNorm() + axes[i].dot(inertia_W[k] * axes[i]);
      } else {
        d[i] += bodies_[k].mass;
      }
    }
  }
  return d;
}

double KinematicChain::EstimateReach() const {
  // the "shoulder": the origin of joint 2's frame (joint 1's for a one-joint chain) at q = 0
  const int n = num_joints();
  const int shoulder = n >= 2 ? 1 : 0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i <= shoulder; ++i) X = X * joints_[i].X_PJ;
  const Eigen::Vector3d p_shoulder = X.translation();
  // largest shoulder-to-tool distance over a Halton sample of the joint box (deterministic)
  static constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
  auto halton = [](int k, int base) {
    double f = 1.0, r = 0.0;
    while (k > 0) {
      f /= base;
      r += f * (k % base);
      k /= base;
    }
    return r;
  };
  double reach = 0.0;
  Eigen::VectorXd q(n);
  for (int k = 1; k <= 4096; ++k) {
    for (int i = 0; i < n; ++i) {
      const double lo = std::isfinite(joints_[i].lower) ? joints_[i].lower : -M_PI;
      const double hi = std::isfinite(joints_[i].upper) ? joints_[i].upper : M_PI;
      q[i] = lo + (hi - lo) * halton(k, kPrimes[i % 16]);
    }
    reach = std::max(reach, (CalcToolPose(q).translation() - p_shoulder).norm());
  }
  return reach;
}

Eigen::Vector3d RotationError(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  const Eigen::AngleAxisd aa(R_a * R_b.transpose());
  return aa.angle() * aa.axis();
}

}  // namespace rpd::robot
