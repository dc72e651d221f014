#include "framework/execution/simulation_backend.h"

#include <fmt/format.h>

#include "framework/robot/inverse_kinematics.h"
#include "framework/robot/simulated_robot.h"
#include "framework/world/relations.h"

namespace rpd::execution::internal {
namespace {

using trace::BoKind;

class SimulationBackend final : public Backend {
 public:
  explicit SimulationBackend(const ExecutionOptions& o) : o_(o) {}
  MoveReport Start(const world::World& w) override {
    const Eigen::VectorXd seed = o_.robot->home;
    const robot::IkResult ik = robot::SolveIk(*o_.robot, IsometryOf(w.manipulator().X_WT), seed);
    if (!ik.ok()) {
      return {false, OutcomeClass::kIkUnreachable, "the initial tool pose: " + ik.reason, 0.0};
    }
    robot_ = robot::SimulatedRobot::Create(*o_.robot, o_.simulation, ik.q);
    // the tray, the containers and their compartment floors catch released parts
    for (const world::SurfaceBox& s : world::FixedSurfaces(w)) {
      robot_->AddSupport(s.name, s.size, IsometryOf(s.X_WC));
    }
    for (const world::Object& obj : w.objects()) {
      if (!obj.movable()) continue;
      robot::ObjectSpec spec;
      spec.name = obj.name;
      const double h = obj.shape.Height();
      if (obj.shape.kind == world::Shape::Kind::kBox) {
        spec.shape = robot::ObjectShape::kBox;
        spec.size = obj.shape.size;
      } else {
        spec.shape = robot::ObjectShape::kCylinder;
        spec.size = Eigen::Vector3d(2 * obj.shape.radius, 2 * obj.shape.radius, h);
      }
      spec.mass = obj.mass > 0.0 ? obj.mass : o_.default_object_mass;
      // the robot's object frame is the shape's centre, the world's its base centre
      robot_->AddObject(spec, IsometryOf(world::Pose(obj.X_WO * Eigen::Vector3d(0, 0, h / 2),
                                                     obj.X_WO.rotation)));
    }
    return {};
  }
  MoveReport Move(BoKind kind, const world::Pose&, const world::Pose& to) override {
    const double t0 = robot_->time();
    robot::MotionResult r;
    if (kind == BoKind::kTransfer) {
      const robot::IkResult ik = TransferIk(*o_.robot, IsometryOf(to), robot_->q(), lookahead_);
      if (!ik.ok()) {
        return {false, OutcomeClass::kIkUnreachable,
                fmt::format("transfer target {} mm: {}", world::FormatPositionMm(to.position),
                            ik.reason),
                0.0};
      }
      r = robot_->MoveJoints(ik.q, o_.limits);
    } else {
      r = robot_->MoveLinear(IsometryOf(to), o_.limits);
    }
    MoveReport out;
    out.duration = robot_->time() - t0;
    const std::string move =
        fmt::format("{} to {} mm", trace::BoName(kind), world::FormatPositionMm(to.position));
    if (r.status == robot::MotionStatus::kUnreachable) {
      return {false, OutcomeClass::kIkUnreachable, fmt::format("{}: {}", move, r.reason),
              out.duration};
    }
    // not settled, NaN, stalled, a budget used up: simulation_failed with the status and the move
    if (!r.ok()) {
      return {false, OutcomeClass::kSimulationFailed,
              fmt::format("{}: {}: {}", robot::MotionStatusName(r.status), move, r.reason),
              out.duration};
    }
    return out;
  }
  std::optional<std::string> Grip(const world::World&, double* duration) override {
    const double t0 = robot_->time();
    Note("grip", robot_->CloseGripper());
    *duration = robot_->time() - t0;
    return robot_->GrippedObject();
  }
  void Ungrip(double* duration) override {
    const double t0 = robot_->time();
    Note("ungrip", robot_->OpenGripper());
    *duration = robot_->time() - t0;
  }
  std::optional<MoveReport> TakeFailure() override {
    std::optional<MoveReport> f = std::move(failure_);
    failure_.reset();
    return f;
  }
  std::optional<world::Pose> ObjectPose(const world::World& w, const std::string& name) override {
    const Eigen::Isometry3d X = robot_->ObjectPose(name);
    const world::Object& obj = w.GetObject(name);
    const Eigen::Quaterniond q(X.linear());
    const Eigen::Vector3d p = X.translation() - q * Eigen::Vector3d(0, 0, obj.shape.Height() / 2);
    return world::Pose(p, q.normalized());
  }

 private:
  void Note(const char* what, const robot::MotionResult& r) {
    if (r.ok() || failure_) return;
    failure_ = MoveReport{
        false, OutcomeClass::kSimulationFailed,
        fmt::format("{}: {}: {}", robot::MotionStatusName(r.status), what, r.reason), r.duration};
  }
  const ExecutionOptions& o_;
  std::unique_ptr<robot::SimulatedRobot> robot_;
  std::optional<MoveReport> failure_;  // of the last grip or ungrip
};

}  // namespace

std::unique_ptr<Backend> MakeSimulationBackend(const ExecutionOptions& options) {
  return std::make_unique<SimulationBackend>(options);
}

}  // namespace rpd::execution::internal
