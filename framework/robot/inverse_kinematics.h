#pragma once

// Inverse kinematics of a KinematicChain: a closed form for 6R arms whose first two axes intersect
// and whose last three axes meet in a point (a spherical wrist: the PUMA), found by structure from
// the chain itself, and a numeric solver (NLopt L-BFGS with analytic gradients, joint limits as
// bounds, deterministic restarts) for any chain. An unreachable target is a returned status with a
// reason, never an exception and never an unchecked configuration: every returned solution is
// verified by forward kinematics.
//
// The closed form uses the product-of-exponentials form of the chain at q = 0 and Paden-Kahan
// subproblems: θ3 from the distance of the wrist centre to the shoulder point (subproblem 3, two
// branches), θ1, θ2 from two intersecting rotations (subproblem 2, two branches), θ4, θ5 from the
// direction of axis 6 (subproblem 2, two branches) and θ6 from subproblem 1: up to 8 solutions.
// Each joint value is then moved by multiples of 2π to the turn nearest the seed inside the limits
// (so θ4 and θ6 use their several turns).

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "framework/robot/kinematic_chain.h"

namespace rpd::robot {

struct RobotModel;

enum class IkStatus {
  kSolved,
  kUnreachable,         ///< no configuration reaches the target (beyond reach, singular geometry)
  kOutsideJointLimits,  ///< geometric solutions exist, none inside the joint limits
};

/// Name of a status ("solved", "unreachable", "outside_joint_limits").
const char* IkStatusName(IkStatus status);

struct IkResult {
  IkStatus status = IkStatus::kUnreachable;
  Eigen::VectorXd q;   ///< the solution (size n) when solved, else the best attempt or empty
  std::string reason;  ///< why it failed (empty when solved)
  double position_error = 0.0;  ///< m, |p_WT(q) - p_target|
  double rotation_error = 0.0;  ///< rad, of the constrained part of the orientation
  bool ok() const { return status == IkStatus::kSolved; }
};

/// What the target constrains.
enum class IkTask {
  kPose,             ///< position and orientation (6 constraints)
  kPositionAndAxis,  ///< position and the direction of the tool z axis (5 constraints)
  kPosition,         ///< position only (3 constraints)
};

struct IkOptions {
  IkTask task = IkTask::kPose;
  double position_tolerance = 1e-6;  ///< m
  double rotation_tolerance = 1e-6;  ///< rad
  int max_starts = 12;               ///< numeric: the seed plus deterministic quasi-random starts
  int max_evaluations_per_start = 400;  ///< numeric
  double orientation_length = 0.1;  ///< m: weight of 1 rad of orientation error in the objective
};

/// True for a chain of six revolute joints whose axes 1 and 2 intersect and axes 4, 5, 6 meet in
/// one point (tolerance 1e-9 m), with axes 1-2, 4-5 and 5-6 not parallel.
bool HasSphericalWristStructure(const KinematicChain& chain);

/// Every closed-form solution (at most 8) inside the joint limits, each joint on the turn nearest
/// `q_seed` (size 6), sorted by distance to the seed. Empty when none. Requires
/// HasSphericalWristStructure (aborts otherwise).
std::vector<Eigen::VectorXd> SolveClosedFormIkAll(const KinematicChain& chain,
                                                  const Eigen::Isometry3d& X_WT,
                                                  const Eigen::VectorXd& q_seed);

/// The closed-form solution nearest `q_seed`, or a status saying why there is none.
IkResult SolveClosedFormIk(const KinematicChain& chain, const Eigen::Isometry3d& X_WT,
                           const Eigen::VectorXd& q_seed, const IkOptions& options = {});

/// Numeric IK for any chain (options.task says what the target constrains). The first start is
/// `q_seed` clamped into the limits, so a good seed gives the nearest solution.
IkResult SolveNumericIk(const KinematicChain& chain, const Eigen::Isometry3d& X_WT,
                        const Eigen::VectorXd& q_seed, const IkOptions& options = {});

/// The model's solver: closed form for kPose targets when model.ik_solver says so, numeric
/// otherwise.
IkResult SolveIk(const RobotModel& model, const Eigen::Isometry3d& X_WT,
                 const Eigen::VectorXd& q_seed, const IkOptions& options = {});

namespace internal {
/// The numeric IK objective (m²) and its gradient (size n, may be null), exposed for tests.
double IkObjective(const KinematicChain& chain, const Eigen::Isometry3d& X_target, IkTask task,
                   double orientation_length, const Eigen::VectorXd& q, Eigen::VectorXd* gradient);
}  // namespace internal

}  // namespace rpd::robot
