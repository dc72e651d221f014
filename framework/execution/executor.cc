#include "framework/execution/executor.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "framework/language/text_format.h"
#include "framework/robot/inverse_kinematics.h"

namespace rpd::execution::internal {

using language::BasicOperation;
using language::Term;
using trace::BoKind;

Executor::Executor(const world::World& initial, const ExecutionOptions& o, Backend* backend)
    : w_(initial), o_(o), backend_(backend) {
  collision_options_ = o.relations;
  collision_options_.contact_margin = std::max(o.relations.contact_margin, 1e-3);
}

bool Executor::Start() {
  w_.SetToolPose(ToolPose(w_.manipulator().X_WT.position));
  const MoveReport r = backend_->Start(w_);
  if (!r.ok) return Abort(r.failure, r.reason);
  return true;
}

Eigen::Vector3d Executor::WithinReach(BoKind kind, const Eigen::Vector3d& from,
                                      const Eigen::Vector3d& to,
                                      const Eigen::Quaterniond& q_WT) const {
  if (o_.robot == nullptr || (kind != BoKind::kDepart && kind != BoKind::kTransfer)) return to;
  const Eigen::VectorXd& seed = o_.robot->home;
  const auto reachable = [&](const Eigen::Vector3d& p) {
    return robot::SolveIk(*o_.robot, IsometryOf(world::Pose(p, q_WT)), seed).ok();
  };
  if (reachable(to)) return to;
  const double floor_z = kind == BoKind::kDepart ? from.z() : -1e9;
  for (double dz = 0.001; dz <= o_.max_reach_lowering + 1e-12; dz += 0.001) {
    const Eigen::Vector3d p(to.x(), to.y(), to.z() - dz);
    if (p.z() <= floor_z) break;
    if (reachable(p)) return p;
  }
  return to;  // unreachable: the backend reports it
}

bool Executor::Step(const BasicOperation& bo) {
  program_.push_back(bo);
  if (bo.is_motion()) {
    if (bo.destination.kind() != Term::Kind::kFrame) {
      return Abort(OutcomeClass::kGoalNotReached,
                   "a motion without a frame: " + language::FormatBasicOperation(bo));
    }
    const world::Pose from = w_.manipulator().X_WT;
    const world::Pose target = ToolPose(bo.destination.frame());
    const world::Pose to(WithinReach(bo.kind, from.position, target.position, target.rotation),
                         target.rotation);
    // the program as run: a target lowered within reach is the one moved to (and translated)
    if ((to.position - target.position).norm() > 0.0) {
      language::Frame f = bo.destination.frame();
      f.p_WT = to.position;
      program_.back().destination = Term::FrameTerm(f);
    }
    if (!CheckPath(from, to)) return false;
    const MoveReport r = backend_->Move(bo.kind, from, to);
    time_ += r.duration;
    if (!r.ok) return Abort(r.failure, r.reason);
    path_length_ += (to.position - from.position).norm();
    w_.SetToolPose(to);
    return true;
  }
  return bo.kind == BoKind::kGrip ? Grip(bo) : Ungrip();
}

bool Executor::Grip(const BasicOperation& bo) {
  double duration = 0.0;
  const std::optional<std::string> got = backend_->Grip(w_, &duration);
  time_ += duration;
  if (auto f = backend_->TakeFailure()) return Abort(f->failure, f->reason);
  const std::string at = world::FormatPositionMm(w_.manipulator().X_WT.position);
  if (!got) {
    if (!missed_) missed_ = fmt::format("grip at {} mm closed on nothing", at);
    return true;
  }
  // a grip of a named object that closed on another one (what the backend holds is held)
  if (bo.object && bo.object->is_symbol() && bo.object->name() != *got && !missed_) {
    missed_ = fmt::format("grip of {} at {} mm closed on {}", bo.object->name(), at, *got);
  }
  if (!w_.manipulator().held) w_.Attach(*got);
  return true;
}

bool Executor::Ungrip() {
  double duration = 0.0;
  backend_->Ungrip(&duration);
  time_ += duration;
  if (auto f = backend_->TakeFailure()) return Abort(f->failure, f->reason);
  if (!w_.manipulator().held) return true;
  const std::string name = w_.Detach();
  if (auto pose = backend_->ObjectPose(w_, name)) w_.MoveObject(name, *pose);
  const world::Object& released = w_.GetObject(name);
  for (const world::Object& other : w_.objects()) {
    if (other.movable() && other.name != name &&
        world::CollidesWith(released.shape, released.X_WO, other, collision_options_)) {
      return Abort(OutcomeClass::kCollision,
                   fmt::format("{} released into {} at {} mm", name, other.name,
                               world::FormatPositionMm(released.X_WO.position)));
    }
  }
  if (!world::DropObject(w_, name, o_.relations) && !dropped_) {
    dropped_ = fmt::format("{} released at {} mm found no support below it", name,
                           world::FormatPositionMm(w_.GetObject(name).X_WO.position));
  }
  return true;
}

bool Executor::Abort(OutcomeClass c, std::string reason) {
  if (!aborted_) {
    aborted_ = c;
    reason_ = std::move(reason);
  }
  return false;
}

bool Executor::CheckPath(const world::Pose& from_pose, const world::Pose& to_pose) {
  const Eigen::Vector3d& from = from_pose.position;
  const Eigen::Vector3d& to = to_pose.position;
  const double d = (to - from).norm();
  const int n = std::max(1, int(std::ceil(d / o_.collision_step)));
  const world::Shape tip = world::Shape::Box(0.004, 0.004, 0.004);
  const std::optional<std::string>& held = w_.manipulator().held;
  const world::Object* held_obj = held ? w_.FindObject(*held) : nullptr;
  for (int i = 1; i <= n; ++i) {
    const double s = double(i) / n;
    const Eigen::Vector3d p = from + (to - from) * s;
    const world::Pose X_WT(p, from_pose.rotation.slerp(s, to_pose.rotation));
    for (const world::Object& obj : w_.objects()) {
      if (obj.movable()) continue;
      if (held_obj) {
        const world::Pose X_WO = X_WT * w_.manipulator().X_TO;
        if (world::CollidesWith(held_obj->shape, X_WO, obj, collision_options_)) {
          return Abort(OutcomeClass::kCollision,
                       fmt::format("{} collides with {} at {} mm (tool)", *held, obj.name,
                                   world::FormatPositionMm(p)));
        }
      }
      const world::Pose X_tip(p - Eigen::Vector3d(0, 0, 0.002));
      if (world::CollidesWith(tip, X_tip, obj, collision_options_)) {
        return Abort(OutcomeClass::kCollision, fmt::format("the tool collides with {} at {} mm",
                                                           obj.name, world::FormatPositionMm(p)));
      }
    }
  }
  return true;
}

}  // namespace rpd::execution::internal
