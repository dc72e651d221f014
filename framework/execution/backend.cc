#include "framework/execution/backend.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/execution/simulation_backend.h"
#include "framework/language/translator.h"
#include "framework/robot/inverse_kinematics.h"
#include "framework/world/relations.h"

namespace rpd::execution::internal {

using trace::BoKind;

std::optional<LineBreak> FollowLine(const robot::RobotModel& model, const world::Pose& from,
                                    const world::Pose& to, Eigen::VectorXd* q) {
  const double length = (to.position - from.position).norm();
  const int n = std::max(1, int(std::ceil(length / kLineSample)));
  for (int i = 1; i <= n; ++i) {
    const double s = double(i) / n;
    LineBreak b;
    b.sample = i;
    b.samples = n;
    b.at = world::Pose(from.position + (to.position - from.position) * s,
                       from.rotation.slerp(s, to.rotation));
    b.ik = robot::SolveIk(model, IsometryOf(b.at), *q);
    if (!b.ik.ok()) return b;
    b.jump = (b.ik.q - *q).cwiseAbs().maxCoeff(&b.joint);
    if (b.jump > kMaxJointStep) return b;
    *q = b.ik.q;
  }
  return std::nullopt;
}

namespace {

// whether the straight lines to `lines` (in order, from X0) are followed from q0 in one arm
// configuration (TransferIk)
bool FollowsLines(const robot::RobotModel& model, const Eigen::VectorXd& q0,
                  const Eigen::Isometry3d& X0, const std::vector<world::Pose>& lines) {
  Eigen::VectorXd q = q0;
  world::Pose from(X0.translation(), Eigen::Quaterniond(X0.linear()));
  for (const world::Pose& to : lines) {
    if (FollowLine(model, from, to, &q)) return false;
    from = to;
  }
  return true;
}

}  // namespace

robot::IkResult TransferIk(const robot::RobotModel& model, const Eigen::Isometry3d& X_WT,
                           const Eigen::VectorXd& seed, const std::vector<world::Pose>& lines) {
  const robot::IkResult nearest = robot::SolveIk(model, X_WT, seed);
  if (!nearest.ok() || lines.empty() ||
      model.ik_solver != robot::IkSolverKind::kClosedFormSphericalWrist) {
    return nearest;
  }
  if (FollowsLines(model, nearest.q, X_WT, lines)) return nearest;
  for (const Eigen::VectorXd& q : robot::SolveClosedFormIkAll(model.chain, X_WT, seed)) {
    if (FollowsLines(model, q, X_WT, lines)) {
      robot::IkResult other = nearest;
      other.q = q;
      return other;
    }
  }
  return nearest;
}

Eigen::Isometry3d ToIsometry(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = language::ToolDownOrientation().toRotationMatrix();
  X.translation() = p;
  return X;
}

Eigen::Isometry3d IsometryOf(const world::Pose& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = X.rotation.toRotationMatrix();
  out.translation() = X.position;
  return out;
}

world::Pose ToolPose(const Eigen::Vector3d& p) {
  return world::Pose(p, language::ToolDownOrientation());
}

world::Pose ToolPose(const language::Frame& f) {
  return f.q_WT ? world::Pose(f.p_WT, f.q_WT->normalized()) : ToolPose(f.p_WT);
}

MoveReport SymbolicBackend::Start(const world::World& w) {
  if (!check_ik_) return {};
  q_ = o_.robot->home;
  return Reach(w.manipulator().X_WT, "the initial tool pose");
}

MoveReport SymbolicBackend::Move(BoKind kind, const world::Pose& from, const world::Pose& to) {
  MoveReport r;
  const double length = (to.position - from.position).norm();
  r.duration = length / o_.estimate_speed;
  if (!check_ik_) return r;
  const std::string what = fmt::format("{} target", trace::BoName(kind));
  if (kind == BoKind::kTransfer) {
    const MoveReport ik = Reach(to, what, /*transfer=*/true);
    return ik.ok ? r : ik;
  }
  // a straight line the arm cannot follow in one configuration: a joint that turns by more than
  // kMaxJointStep over one 2 cm sample (an elbow or wrist flip; the simulated robot refuses such
  // a line too, robot::SimulatedRobot::MoveLinear)
  const std::optional<LineBreak> b = FollowLine(*o_.robot, from, to, &q_);
  if (!b) return r;
  if (!b->ik.ok()) {
    return {
        false, OutcomeClass::kIkUnreachable,
        fmt::format("{} {} mm: {}", what, world::FormatPositionMm(b->at.position), b->ik.reason),
        0.0};
  }
  return {false, OutcomeClass::kIkUnreachable,
          fmt::format("{} to {} mm: the straight line leaves the arm's configuration at {:.0f}% "
                      "of its length: joint '{}' would jump {:.3g} rad there",
                      trace::BoName(kind), world::FormatPositionMm(to.position),
                      100.0 * (b->sample - 1) / b->samples,
                      o_.robot->chain.joint(static_cast<int>(b->joint)).name, b->jump),
          0.0};
}

std::optional<std::string> SymbolicBackend::Grip(const world::World& w, double* duration) {
  *duration = o_.estimate_grip_time;
  return world::FindObjectAtTool(w, o_.relations);
}

MoveReport SymbolicBackend::Reach(const world::Pose& X_WT, const std::string& what, bool transfer) {
  const robot::IkResult ik = transfer ? TransferIk(*o_.robot, IsometryOf(X_WT), q_, lookahead_)
                                      : robot::SolveIk(*o_.robot, IsometryOf(X_WT), q_);
  if (!ik.ok()) {
    return {false, OutcomeClass::kIkUnreachable,
            fmt::format("{} {} mm: {}", what, world::FormatPositionMm(X_WT.position), ik.reason),
            0.0};
  }
  q_ = ik.q;
  return {};
}

std::unique_ptr<Backend> MakeBackend(const ExecutionOptions& o, bool dry_run) {
  if (!dry_run && o.simulate) {
    if (o.robot == nullptr) {
      throw ConfigError("execution: simulate is set but no robot model is given");
    }
    return MakeSimulationBackend(o);
  }
  return std::make_unique<SymbolicBackend>(o, !dry_run && o.robot != nullptr);
}

}  // namespace rpd::execution::internal
