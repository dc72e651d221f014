#pragma once

// The robot simulated in Simbody (hidden behind a pimpl: no Simbody header leaks from here).
//
// Model: one body per chain joint (Pin or Slider mobilizers whose frames are rotated so that the
// URDF axis becomes Simbody's pin Z / slider X), mass properties re-expressed about the body
// origin, uniform gravity, compliant one-sided spring-damper joint stops whose stiffness and
// damping are scaled to each joint's inertia (stop_frequency_hz, stop_damping_ratio), URDF joint
// damping. Control: the joint servo is a Force::Custom evaluated at every integrator stage: PD on
// the set-point with first-order hold (q_sp + q̇_sp (t - t_k)) plus gravity compensation from the
// chain (including a gripped payload). The set-points live in a discrete state variable of that
// force and change every 1/setpoint_rate_hz seconds. The gains are scaled per joint to the diagonal
// of the mass matrix at the start configuration (servo_bandwidth_hz, servo_damping_ratio). Objects:
// a resting object is not part of the multibody system (only its pose is kept); the gripped object
// is a body welded to the last link by a Weld mobilizer (no degrees of freedom, no constraint),
// added by rebuilding the system at the grasp and removed at the release. Supports (AddSupport:
// tray, shelf board, table) are static boxes outside the multibody system. At the release the
// object drops vertically onto the highest top surface under its footprint among the supports and
// the other resting objects (LastRelease reports which and how far); with nothing below it stays
// where it was released. Contact is not simulated (README.md). The gripper's jaws are kinematic:
// the width moves at GripperParams::speed toward its command and stops on an object between the
// jaws.
//
// Errors: invalid configs throw rpd::ConfigError; expected failures (unreachable targets, a
// simulation that produced NaN, checked after every internal integrator step, an integration that
// stalls, a budget that runs out) are returned in MotionResult with a reason. After a NaN, a stall
// or the end of the time budget the robot is marked failed() and every further motion returns
// that status (failure_status()).
//
// Bounded by construction (SimulationConfig budgets): every set-point interval gets a bounded
// number of integrator steps, every move a simulated-time budget derived from its length and the
// motion limits, the robot a simulated-time budget in all; a straight line is slowed down at most
// max_slowdowns times, and one whose joint path jumps (the arm would have to change its
// configuration, e.g. at a joint limit) is refused before anything moves.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "framework/core/yaml_archive.h"
#include "framework/robot/robot_model.h"

namespace rpd::robot {

/// Integrators offered: ExponentialEuler (ours, the default: README "ExponentialEuler") and
/// Simbody's, by their Simbody names.
inline const std::vector<std::string>& IntegratorNames() {
  static const std::vector<std::string> names = {
      "ExponentialEuler",  "RungeKuttaMerson",   "RungeKutta3", "RungeKuttaFeldberg",
      "SemiExplicitEuler", "SemiExplicitEuler2", "Verlet"};
  return names;
}

struct SimulationConfig {
  /// one of IntegratorNames(). ExponentialEuler: fixed steps of the set-point period (or of at
  /// most fixed_step), one Simbody evaluation each, the servo/damping/stop part of every joint
  /// solved exactly (tool error ~1e-2 mm against a 1e-9 reference in teleoperation)
  std::string integrator = "ExponentialEuler";
  double accuracy = 1e-3;  ///< relative accuracy of error-controlled integration
  double fixed_step =
      0.0;  ///< s; > 0: fixed step without error control; SemiExplicitEuler needs it
  double setpoint_rate_hz = 100.0;  ///< servo set-point update rate
  double gravity = 9.81;            ///< m/s², along -z of the world
  bool servo = true;                ///< joint servo on
  /// "computed_torque": τ = M(q) (Kp e + Kd ė) + g(q) (Simbody's mass matrix, uniform bandwidth);
  /// "pd_gravity": τ = Kp e + Kd ė + g(q) with gains scaled per joint to M_ii at the start pose
  std::string servo_type = "computed_torque";
  double servo_bandwidth_hz = 8.0;
  /// clamp each joint's servo torque to the URDF effort limit (joints without one are not
  /// clamped); off by default because the PUMA 260's limits are estimates (robots/puma260)
  bool effort_limits = false;
  double servo_damping_ratio = 1.0;
  bool joint_stops = true;
  double stop_frequency_hz = 50.0;  ///< natural frequency of a joint against its stop
  /// damping ratio of a joint against its stop: c = 2 ζ M_ii ω (one-sided: the stop never pulls)
  double stop_damping_ratio = 0.5;
  bool joint_damping = true;       ///< apply URDF <dynamics damping>
  double dls_damping = 0.02;       ///< λ of damped least squares (resolved rate), m
  double cartesian_gain = 10.0;    ///< 1/s, pose-error feedback of resolved-rate control
  double settle_time = 0.5;        ///< s, longest wait at the end of a move for the servo to settle
  double settle_tolerance = 1e-4;  ///< m, tool position error that ends the settling early

  // budgets: every simulated motion ends, with a status when one is exceeded (README "Budgets")
  /// a programmed move (MoveJoints, MoveLinear) may take at most move_time_factor times its
  /// duration at the given motion limits, plus move_time_margin, plus settle_time (simulated
  /// seconds); a straight line that would have to be slowed down beyond that is refused
  /// (kBudgetExceeded, nothing moved)
  double move_time_factor = 4.0;
  double move_time_margin = 1.0;  ///< s
  /// how often a straight line whose joint path exceeds the joint velocity limits is slowed
  /// down and planned again before it is refused (kUnreachable)
  int max_slowdowns = 3;
  /// s of simulated time (from t = 0) the robot may run in all; at the end of it the running
  /// motion and every later one return kBudgetExceeded
  double time_budget = 3600.0;
  /// integrator steps allowed per simulated second (each set-point interval gets at least
  /// kMinStepsPerInterval): an integration that needs more (tiny steps, e.g. an error-controlled
  /// integrator crawling on a stiff stop) is stopped as kStalled
  double max_steps_per_second = 1e5;
  static constexpr int kMinStepsPerInterval = 100;

  /// Throws rpd::ConfigError naming the field when a value is invalid.
  void Validate() const;

  template <class Archive>
  void Serialize(Archive* a) {
    using core::Doc;
    using core::Range;
    a->Visit("integrator", &integrator, core::OneOf{IntegratorNames()}, Doc{"Simbody integrator"});
    a->Visit("accuracy", &accuracy, Range{1e-14, 1.0}, Doc{"relative accuracy (error control)"});
    a->Visit("fixed_step", &fixed_step, Range{0.0, 1.0},
             Doc{"s; > 0: fixed step, no error control"});
    a->Visit("setpoint_rate_hz", &setpoint_rate_hz, Range{1.0, 1e5}, Doc{"servo set-point rate"});
    a->Visit("gravity", &gravity, Range{0.0, 100.0}, Doc{"m/s^2 along -z"});
    a->Visit("servo", &servo, Doc{"joint servo on"});
    a->Visit("servo_type", &servo_type, core::OneOf{{"computed_torque", "pd_gravity"}},
             Doc{"joint servo law"});
    a->Visit("servo_bandwidth_hz", &servo_bandwidth_hz, Range{0.01, 1000.0});
    a->Visit("effort_limits", &effort_limits, Doc{"clamp servo torques to the URDF effort limits"});
    a->Visit("servo_damping_ratio", &servo_damping_ratio, Range{0.0, 10.0});
    a->Visit("joint_stops", &joint_stops, Doc{"compliant stops at the URDF limits"});
    a->Visit("stop_frequency_hz", &stop_frequency_hz, Range{0.01, 10000.0});
    a->Visit("stop_damping_ratio", &stop_damping_ratio, Range{0.0, 10.0});
    a->Visit("joint_damping", &joint_damping, Doc{"apply URDF <dynamics damping>"});
    a->Visit("dls_damping", &dls_damping, Range{0.0, 10.0}, Doc{"damped least squares lambda"});
    a->Visit("cartesian_gain", &cartesian_gain, Range{0.0, 1000.0}, Doc{"1/s"});
    a->Visit("settle_time", &settle_time, Range{0.0, 100.0}, Doc{"s"});
    a->Visit("settle_tolerance", &settle_tolerance, Range{0.0, 1.0}, Doc{"m"});
    a->Visit("move_time_factor", &move_time_factor, Range{1.0, 1e6},
             Doc{"a move's budget: this times its duration at the limits, plus the margin"});
    a->Visit("move_time_margin", &move_time_margin, Range{0.0, 1e6}, Doc{"s"});
    a->Visit("max_slowdowns", &max_slowdowns, Range{0, 100},
             Doc{"slow-downs of a straight line to the joint velocity limits"});
    a->Visit("time_budget", &time_budget, Range{1e-3, 1e9}, Doc{"s of simulated time in all"});
    a->Visit("max_steps_per_second", &max_steps_per_second, Range{1.0, 1e12},
             Doc{"integrator steps per simulated second before the run counts as stalled"});
    if (a->reading() && integrator == "SemiExplicitEuler" && fixed_step <= 0.0) {
      a->Fail("fixed_step", "SemiExplicitEuler needs fixed_step > 0");
    }
  }
};

/// Velocity and acceleration limits of programmed moves (VAL II SPEED, in SI).
struct MotionLimits {
  double linear_speed = 0.25;         ///< m/s (MoveLinear)
  double linear_acceleration = 1.0;   ///< m/s²
  double angular_speed = 1.5;         ///< rad/s (MoveLinear)
  double angular_acceleration = 6.0;  ///< rad/s²
  double joint_speed_fraction = 0.5;  ///< of each URDF velocity limit (MoveJoints); 1 rad/s if none
  double joint_acceleration = 4.0;    ///< rad/s² or m/s² (MoveJoints)

  template <class Archive>
  void Serialize(Archive* a) {
    using core::Doc;
    using core::Range;
    a->Visit("linear_speed", &linear_speed, Range{1e-6, 10.0}, Doc{"m/s, MOVES"});
    a->Visit("linear_acceleration", &linear_acceleration, Range{1e-6, 100.0}, Doc{"m/s^2"});
    a->Visit("angular_speed", &angular_speed, Range{1e-6, 100.0}, Doc{"rad/s, MOVES"});
    a->Visit("angular_acceleration", &angular_acceleration, Range{1e-6, 1000.0}, Doc{"rad/s^2"});
    a->Visit("joint_speed_fraction", &joint_speed_fraction, Range{1e-6, 1.0},
             Doc{"of each URDF velocity limit, MOVE"});
    a->Visit("joint_acceleration", &joint_acceleration, Range{1e-6, 1000.0},
             Doc{"rad/s^2 or m/s^2, MOVE"});
  }
};

enum class MotionStatus {
  kOk,
  kUnreachable,  ///< a target (or a point of the path) has no IK solution; nothing moved past it
  kNotSettled,   ///< the move ran but the tool did not settle within settle_time
  kSimulationFailed,  ///< NaN or integrator failure (the robot is now failed())
  /// the integrator made no progress: more steps in a set-point interval than
  /// max_steps_per_second allows (the robot is now failed())
  kStalled,
  /// a budget is used up: the move would take longer than its budget (nothing moved), or the
  /// robot's time_budget ran out (the robot is now failed())
  kBudgetExceeded,
};

const char* MotionStatusName(MotionStatus status);

struct MotionResult {
  MotionStatus status = MotionStatus::kOk;
  std::string reason;
  double duration = 0.0;        ///< simulated seconds
  double position_error = 0.0;  ///< m, tool position vs the target at the end
  double rotation_error = 0.0;  ///< rad
  bool ok() const { return status == MotionStatus::kOk; }
};

/// What one teleoperation period did.
struct TeleopReport {
  MotionStatus status = MotionStatus::kOk;
  std::string reason;
  double position_error = 0.0;  ///< m, actual tool position vs the integrated command
  double rotation_error = 0.0;  ///< rad
  bool limited = false;         ///< a joint limit or velocity limit cut the command
};

/// What a release did (SimulatedRobot::LastRelease).
struct ReleaseInfo {
  std::string object;   ///< the released object
  std::string support;  ///< the support or resting object it landed on; empty: nothing below
  double drop = 0.0;    ///< m it fell (negative, down to -kReleaseTolerance: lifted onto a surface)
};

enum class ObjectShape { kBox, kCylinder };

/// A rigid object: a box (size = full lengths along its x, y, z) or a cylinder (axis z;
/// size = (diameter, diameter, height)). Its frame O sits at the geometric centre.
struct ObjectSpec {
  std::string name;
  ObjectShape shape = ObjectShape::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Constant(0.03);  ///< m
  double mass = 0.05;                                      ///< kg
};

class SimulatedRobot {
 public:
  /// Builds the Simbody system for `model` at configuration q0 (size n; empty: mid-range clamped
  /// zero), at rest, with the set-point at q0 and the gripper open. Throws rpd::ConfigError for an
  /// invalid config and rpd::DataError for a q0 of the wrong size or outside the limits.
  static std::unique_ptr<SimulatedRobot> Create(const RobotModel& model,
                                                const SimulationConfig& config = {},
                                                const Eigen::VectorXd& q0 = {});
  ~SimulatedRobot();
  SimulatedRobot(const SimulatedRobot&) = delete;
  SimulatedRobot& operator=(const SimulatedRobot&) = delete;

  const RobotModel& model() const;
  const SimulationConfig& config() const;

  double time() const;               ///< s
  Eigen::VectorXd q() const;         ///< joint positions, size n
  Eigen::VectorXd v() const;         ///< joint velocities, size n
  Eigen::VectorXd setpoint() const;  ///< current servo set-point, size n
  /// Tool pose from the simulated joint positions (forward kinematics of the chain).
  Eigen::Isometry3d ToolPose() const;
  /// Tool pose as Simbody computes it (realizes positions; for cross-checks).
  Eigen::Isometry3d SimbodyToolPose() const;
  /// The integrated Cartesian command of teleoperation (starts at the tool pose).
  Eigen::Isometry3d CommandedToolPose() const;

  /// Sets positions and velocities (sizes n), the set-point to q, resets the teleop command.
  /// Throws DataError on wrong sizes.
  void SetState(const Eigen::VectorXd& q, const Eigen::VectorXd& v);

  /// Kinetic and total (kinetic + gravity + stop) energy of the whole system, J.
  double KineticEnergy() const;
  double TotalEnergy() const;

  /// Adds a free rigid object resting (held) at X_WO. Throws DataError for a duplicate name, a
  /// non-positive mass or size. Rebuilds the Simbody system (cost ~ms), keeping the state.
  void AddObject(const ObjectSpec& spec, const Eigen::Isometry3d& X_WO);
  /// Same, with the parts given separately.
  void AddObject(const std::string& name, ObjectShape shape, const Eigen::Vector3d& size,
                 double mass, const Eigen::Isometry3d& X_WO);
  std::vector<std::string> ObjectNames() const;
  /// Throws DataError for an unknown name.
  Eigen::Isometry3d ObjectPose(const std::string& name) const;
  /// The gripped object, if any.
  std::optional<std::string> GrippedObject() const;
  /// The object's pose as Simbody has it: for the gripped object the transform of its welded body
  /// (realizes positions); for a resting object (not a Simbody body) its stored pose. Throws
  /// DataError for an unknown name.
  Eigen::Isometry3d SimbodyObjectPose(const std::string& name) const;

  /// A surface counts as under a released object when its top is at most this far above the
  /// object's bottom (m): the object is then lifted onto it; a surface higher than that would
  /// have the object start inside it and is ignored.
  static constexpr double kReleaseTolerance = 1e-3;
  /// Adds a static support: a box of full lengths `size` (m) with its centre frame at X_WS, whose
  /// z axis must be vertical (a tray, shelf board or table top, rotated about the vertical only).
  /// It is not part of the multibody system and nothing collides with it; it only catches released
  /// objects (see LastRelease). Throws DataError for an empty name, a name used by a support or
  /// an object, a non-positive or non-finite size, or a tilted support.
  void AddSupport(const std::string& name, const Eigen::Vector3d& size,
                  const Eigen::Isometry3d& X_WS);
  std::vector<std::string> SupportNames() const;
  /// The last release: the released object drops vertically (orientation kept, no tipping) onto
  /// the highest top surface that overlaps its footprint (the horizontal bounding box of its
  /// shape) among the supports and the other resting objects, if that top is at most
  /// kReleaseTolerance above the object's bottom; with nothing below, support is empty, drop 0
  /// and the object stays where it was released. Empty before the first release.
  const std::optional<ReleaseInfo>& LastRelease() const;

  /// Non-blocking: the jaws move toward open (false) or closed (true) during the following steps;
  /// closing stops on an object between the jaws and welds it to the gripper; opening releases it.
  void CommandGripper(bool close);
  /// Blocking: opens (releases any object) and simulates, holding the arm, until the jaws stop.
  MotionResult OpenGripper();
  /// Blocking: closes and simulates until the jaws stop (on an object: gripped, welded).
  MotionResult CloseGripper();
  double GripperWidth() const;   ///< m (0 when the model has no gripper)
  double GripperCounts() const;  ///< encoder counts (device units)

  /// Holds the current set-point for `duration` seconds.
  MotionResult Advance(double duration);

  /// Resolved-rate teleoperation: the tool twist V_WT = [ω; v] (world frame, rad/s and m/s at the
  /// tool origin) is commanded for the next `period` seconds (e.g. 0.01). The command pose is
  /// integrated; set-points follow it by damped least squares with pose-error feedback at every
  /// set-point tick. For chains with fewer than 6 joints only the translational rows are used.
  TeleopReport StepTeleop(const Eigen::Matrix<double, 6, 1>& V_WT, double period);

  /// Joint-interpolated move (VAL II MOVE): synchronized trapezoidal profile, then settling.
  MotionResult MoveJoints(const Eigen::VectorXd& q_target, const MotionLimits& limits = {});

  /// Straight-line Cartesian move (VAL II MOVES): position on a line, orientation by slerp, one
  /// trapezoidal profile, IK at every set-point tick (nearest branch), then settling. For chains
  /// with fewer than 6 joints the orientation is not constrained (position-only IK).
  MotionResult MoveLinear(const Eigen::Isometry3d& X_WT_target, const MotionLimits& limits = {});

  /// Called after every set-point update (every 1/setpoint_rate_hz, or shorter in a profile's
  /// last ticks) with the simulated time and the new set-point, e.g. to check or record a
  /// commanded trajectory; an empty function removes it.
  void SetSetpointObserver(std::function<void(double t, const Eigen::VectorXd& setpoint)> observer);

  bool failed() const;
  const std::string& failure() const;
  /// What stopped a failed() robot (kSimulationFailed, kStalled or kBudgetExceeded); kOk otherwise.
  MotionStatus failure_status() const;

  /// Number of Simbody integrator steps taken so far (internal steps; for benchmarks). q and u are
  /// checked for NaN after every one of them.
  long long num_steps() const;

 private:
  SimulatedRobot();
  class Impl;
  std::unique_ptr<Impl> impl_;
};

/// A trapezoidal (or triangular) velocity profile of a normalized path parameter s: 0 -> 1.
struct TrapezoidProfile {
  double v_max = 0.0;  ///< 1/s
  double a_max = 0.0;  ///< 1/s²
  double t_accel = 0.0, t_cruise = 0.0, duration = 0.0;
  /// Profile for ds/dt <= v_max, |d²s/dt²| <= a_max (both > 0).
  static TrapezoidProfile Make(double v_max, double a_max);
  double Position(double t) const;  ///< s(t), clamped to [0, 1]
  double Velocity(double t) const;  ///< ds/dt
};

}  // namespace rpd::robot
