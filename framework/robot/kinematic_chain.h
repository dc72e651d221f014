#pragma once

// A serial kinematic chain (our own type, filled from a URDF by robot_model.h) and the kinematics
// computed from it: forward kinematics, the geometric Jacobian, gravity torques and the diagonal of
// the joint-space inertia. All SI: metres, radians, kilograms, seconds.
//
// Frames follow URDF: body i (moved by joint i) has its frame at joint i's frame J_i; at q_i = 0
// the body frame coincides with J_i, whose pose in the parent body is X_PJ. A revolute joint
// rotates the body about `axis` (a unit vector in J_i), a prismatic one translates it along `axis`.
// Fixed joints of the URDF are folded into the neighbouring X_PJ and into the bodies' inertias. The
// tool frame T is fixed in the last body (X_LT).

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rpd::robot {

enum class JointType { kRevolute, kPrismatic };

/// Mass properties of one body, in its own frame B.
struct Inertial {
  double mass = 0.0;                                ///< kg
  Eigen::Vector3d p_BCm = Eigen::Vector3d::Zero();  ///< centre of mass in B, m
  Eigen::Matrix3d I_Cm_B =
      Eigen::Matrix3d::Zero();  ///< inertia about the centre of mass, B axes, kg·m²
};

/// Combines two inertials expressed in the same frame.
Inertial CombineInertials(const Inertial& a, const Inertial& b);

/// Re-expresses `in` (given in frame C) in frame B, where X_BC is C's pose in B.
Inertial TransformInertial(const Inertial& in, const Eigen::Isometry3d& X_BC);

/// Inertia about the body origin in B axes (what Simbody's MassProperties wants), kg·m².
Eigen::Matrix3d InertiaAboutOrigin(const Inertial& in);

struct ChainJoint {
  std::string name;
  JointType type = JointType::kRevolute;
  bool continuous = false;  ///< URDF "continuous": no position limits
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< joint frame in the parent body
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         ///< unit axis in the joint frame
  double lower = 0.0;           ///< rad or m (-inf for continuous joints)
  double upper = 0.0;           ///< rad or m (+inf for continuous joints)
  double velocity_limit = 0.0;  ///< rad/s or m/s (0: not given)
  double effort_limit = 0.0;    ///< N·m or N (0: not given)
  double damping = 0.0;         ///< N·m·s/rad or N·s/m (URDF <dynamics damping>)
  std::string child_link;       ///< URDF link moved by the joint (fixed children folded in)
};

/// The chain: joints[i] moves body i, whose mass properties are bodies[i].
class KinematicChain {
 public:
  KinematicChain() = default;
  /// Throws rpd::DataError if sizes disagree, an axis is not unit length, a limit is reversed or
  /// a body has non-positive mass.
  KinematicChain(std::string base_link, std::vector<ChainJoint> joints,
                 std::vector<Inertial> bodies, Eigen::Isometry3d X_LT, std::string tool_link);

  int num_joints() const { return static_cast<int>(joints_.size()); }
  const std::vector<ChainJoint>& joints() const { return joints_; }
  const ChainJoint& joint(int i) const { return joints_.at(i); }
  const std::vector<Inertial>& bodies() const { return bodies_; }
  const std::string& base_link() const { return base_link_; }
  const std::string& tool_link() const { return tool_link_; }
  /// Tool frame T in the last body's frame.
  const Eigen::Isometry3d& X_LT() const { return X_LT_; }

  Eigen::VectorXd lower_limits() const;
  Eigen::VectorXd upper_limits() const;
  Eigen::VectorXd velocity_limits() const;
  /// True if every q_i lies in [lower_i - tol, upper_i + tol].
  bool WithinLimits(const Eigen::VectorXd& q, double tol = 0.0) const;
  /// q clamped into the limits.
  Eigen::VectorXd Clamp(const Eigen::VectorXd& q) const;

  /// Body poses X_WB_i (i = 0..n-1) for the configuration q (size n). The world is the base link.
  void CalcBodyPoses(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>* X_WB) const;

  /// Tool pose X_WT for q (size n).
  Eigen::Isometry3d CalcToolPose(const Eigen::VectorXd& q) const;

  /// Geometric Jacobian of the tool frame, 6 x n, rows [ω_WT; v_WT] (angular velocity, then the
  /// velocity of the tool origin), both expressed in the world frame.
  Eigen::MatrixXd CalcJacobian(const Eigen::VectorXd& q) const;

  /// Tool pose and Jacobian together (one pass).
  void CalcToolPoseAndJacobian(const Eigen::VectorXd& q, Eigen::Isometry3d* X_WT,
                               Eigen::MatrixXd* J) const;

  /// Generalized force that balances gravity g_W (m/s², e.g. (0,0,-9.81)), size n, N·m or N.
  /// `payload` (expressed in the tool frame T, may have zero mass) is carried by the last body.
  Eigen::VectorXd CalcGravityCompensation(const Eigen::VectorXd& q, const Eigen::Vector3d& g_W,
                                          const Inertial& payload = Inertial{}) const;

  /// Diagonal of the joint-space mass matrix M(q), size n (kg·m² or kg).
  Eigen::VectorXd CalcMassMatrixDiagonal(const Eigen::VectorXd& q) const;

  /// Estimated reach, m: the largest distance from the shoulder (the origin of joint 2's frame at
  /// q = 0; joint 1's for a one-joint chain) to the tool origin over 4096 quasi-random
  /// configurations inside the limits (a slight underestimate of the true maximum).
  double EstimateReach() const;

 private:
  std::string base_link_;
  std::string tool_link_;
  std::vector<ChainJoint> joints_;
  std::vector<Inertial> bodies_;
  Eigen::Isometry3d X_LT_ = Eigen::Isometry3d::Identity();
};

/// The rotation error vector between two orientations: the axis-angle vector of R_a * R_bᵀ (rad),
/// zero when they agree.
Eigen::Vector3d RotationError(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b);

}  // namespace rpd::robot
