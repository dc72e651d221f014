#pragma once

// Where the BOs of a program go (internal to framework/execution): the Backend interface and
// the symbolic backend (the world model only; IK checked along every motion when a robot is
// given). The simulated one (the Simbody PUMA) is in simulation_backend.h.
//   in:  BO motions (kind, from, to: tool poses, TCP positions in metres, the tool pointing down,
//        turned about the vertical by the frame's yaw), grips, ungrips,
//        the world model as the executor keeps it;
//   out: MoveReport (ok, or a failure class and reason; the duration in seconds), the gripped
//        object's name, a released object's pose when the backend knows it.

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "framework/execution/execution_options.h"
#include "framework/execution/outcome.h"
#include "framework/language/operator.h"
#include "framework/robot/inverse_kinematics.h"
#include "framework/world/world.h"

namespace rpd::execution::internal {

/// rad a joint may turn over one 2 cm sample of a straight line before the line counts as
/// leaving the arm's configuration (the symbolic check; the simulated robot bisects instead)
inline constexpr double kMaxJointStep = 1.0;
/// m between the samples of that check
inline constexpr double kLineSample = 0.02;

/// Where a straight line stops being followed in one arm configuration (FollowLine).
struct LineBreak {
  int sample = 0;  ///< 1-based, of `samples`
  int samples = 0;
  world::Pose at;          ///< the sample's tool pose
  robot::IkResult ik;      ///< its IK (not ok: no solution there)
  Eigen::Index joint = 0;  ///< with ik ok: the joint that would turn by `jump` rad
  double jump = 0.0;
};

/// Follows the straight line from `from` to `to` (kLineSample samples, the orientation
/// interpolated) from the configuration *q, each sample solved from the one before: the first
/// sample without an IK solution or turning a joint by more than kMaxJointStep, or nullopt when
/// the whole line is followed (*q is then the configuration at its end). The one line check of
/// the symbolic backend and of TransferIk.
std::optional<LineBreak> FollowLine(const robot::RobotModel& model, const world::Pose& from,
                                    const world::Pose& to, Eigen::VectorXd* q);

/// The arm configuration of a joint move (a transfer) to X_WT: the IK solution nearest `seed`,
/// unless the straight lines that follow the move (`lines`, their targets in order, the VAL II
/// MOVES up to the next MOVE: the approach, the depart) cannot be followed from it in one arm
/// configuration (2 cm samples, each solved from the one before, no joint turning more than
/// kMaxJointStep: a wrist at its limit); then the nearest closed-form solution from which they
/// can (the configuration a VAL II programmer selects with ABOVE / BELOW, LEFTY / RIGHTY, FLIP /
/// NOFLIP before the MOVE). The nearest when none can, or the solver is not closed-form.
robot::IkResult TransferIk(const robot::RobotModel& model, const Eigen::Isometry3d& X_WT,
                           const Eigen::VectorXd& seed, const std::vector<world::Pose>& lines);

/// The tool pointing down (language::ToolDownOrientation) at p.
Eigen::Isometry3d ToIsometry(const Eigen::Vector3d& p);
/// A pose as an isometry.
Eigen::Isometry3d IsometryOf(const world::Pose& X);
/// The world model's tool pose pointing down at p (language::ToolDownOrientation).
world::Pose ToolPose(const Eigen::Vector3d& p);
/// The tool pose of a frame: its orientation, or language::ToolDownOrientation when it has none.
world::Pose ToolPose(const language::Frame& f);

struct MoveReport {
  bool ok = true;
  OutcomeClass failure = OutcomeClass::kSucceeded;
  std::string reason;
  double duration = 0.0;
};

// Where motions go: the world model alone or the Simbody robot.
class Backend {
 public:
  virtual ~Backend() = default;
  virtual MoveReport Start(const world::World& w) = 0;
  virtual MoveReport Move(trace::BoKind kind, const world::Pose& from, const world::Pose& to) = 0;
  // The gripped object's name or nullopt; `w` is the world model before the grip.
  virtual std::optional<std::string> Grip(const world::World& w, double* duration) = 0;
  virtual void Ungrip(double* duration) = 0;
  // The pose of a released object (reference point), when the backend knows it.
  virtual std::optional<world::Pose> ObjectPose(const world::World& w, const std::string& name) = 0;
  // A failure of the last Grip or Ungrip (the simulated robot stopped), once.
  virtual std::optional<MoveReport> TakeFailure() { return std::nullopt; }
  // The straight-line targets that follow the next transfer (TransferIk), set before it.
  void SetLookahead(std::vector<world::Pose> lines) { lookahead_ = std::move(lines); }

 protected:
  std::vector<world::Pose> lookahead_;
};

/// The world model only: durations from the symbolic time model (ExecutionOptions::
/// estimate_speed, estimate_grip_time); with `check_ik`, every motion's target pose (and poses
/// every 2 cm along straight lines, the orientation interpolated) must have an IK solution,
/// searched from the previous one, starting at the robot's home configuration.
class SymbolicBackend final : public Backend {
 public:
  SymbolicBackend(const ExecutionOptions& o, bool check_ik) : o_(o), check_ik_(check_ik) {}
  MoveReport Start(const world::World& w) override;
  MoveReport Move(trace::BoKind kind, const world::Pose& from, const world::Pose& to) override;
  std::optional<std::string> Grip(const world::World& w, double* duration) override;
  void Ungrip(double* duration) override { *duration = o_.estimate_grip_time; }
  std::optional<world::Pose> ObjectPose(const world::World&, const std::string&) override {
    return std::nullopt;
  }

 private:
  MoveReport Reach(const world::Pose& X_WT, const std::string& what, bool transfer = false);
  const ExecutionOptions& o_;
  bool check_ik_;
  Eigen::VectorXd q_;
};

/// The backend of a run: the simulated robot when options.simulate (and not a dry run), else the
/// symbolic one, checking IK when a robot is given (and not a dry run). Throws rpd::ConfigError
/// when simulate is set without a robot.
std::unique_ptr<Backend> MakeBackend(const ExecutionOptions& options, bool dry_run);

}  // namespace rpd::execution::internal
