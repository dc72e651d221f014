#include "framework/demo/demonstrator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "framework/core/error.h"
#include "framework/core/provenance.h"
#include "framework/core/random.h"
#include "framework/demo/operator_model.h"
#include "framework/robot/inverse_kinematics.h"
#include "framework/robot/library_versions.h"
#include "framework/world/manipulation.h"
#include "framework/world/relations.h"

namespace rpd::demo {
namespace {

using trace::BoKind;

Eigen::Isometry3d ToIsometry(const world::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = pose.position;
  X.linear() = pose.rotation.normalized().toRotationMatrix();
  return X;
}

world::Pose ToPose(const Eigen::Isometry3d& X) {
  return world::Pose(X.translation(), Eigen::Quaterniond(X.linear()).normalized());
}

// The robot's object frame sits at the shape's geometric centre; the world's at its base centre.
Eigen::Isometry3d CentreFromBase(const world::Pose& X_WO, double height) {
  return ToIsometry(X_WO) * Eigen::Translation3d(0.0, 0.0, 0.5 * height);
}
world::Pose BaseFromCentre(const Eigen::Isometry3d& X_WC, double height) {
  return ToPose(X_WC * Eigen::Translation3d(0.0, 0.0, -0.5 * height));
}

// One phase of the demonstration (a BO being performed).
struct Phase {
  BoKind bo = BoKind::kTransfer;
  int group = 0;
  int step = 0;                                   // 0..7 within the manipulation
  bool gripper = false;                           // grip / ungrip: a button phase
  Eigen::Vector3d aim = Eigen::Vector3d::Zero();  // move: TCP aim point, m
  double speed = 0.0;                             // move: largest desired speed, m/s
  bool one_axis = false;                          // move: one axis at a time
  // move to a grasp: the direction the jaws close along (unit, world; zero: not a grasp). Where
  // the arm nears a wrist limit the tool tilts (teleoperation's damped least squares at the
  // clamp), so it need not be a world axis
  Eigen::Vector3d jaw_axis = Eigen::Vector3d::Zero();
};

// a world axis whose share of the jaws' closing direction exceeds this is aligned finely
constexpr double kJawAxisShare = 0.05;
// after an overshoot the operator moves that axis this much slower
constexpr double kCorrectionFactor = 0.6;
// s: a motion that has not progressed for this long is given up (departs and transfers)
constexpr double kStallTime = 3.0;

// The ideal waypoints of one manipulation, fixed when its phases are planned.
struct ManipulationGeometry {
  std::string object;
  double height = 0.0;          // object height, m
  Eigen::Vector3d pick_tcp;     // TCP at the grasp (ideal)
  Eigen::Vector3d target_base;  // object reference point at the target (ideal)
  Eigen::Vector3d place_tcp;    // TCP at the release (ideal, from the actual grasp offset)
};

enum class Stage { kWaiting, kActive, kHesitating };

// The last `capacity` values of a quantity sampled at every period start (index k at t = k h): what
// the operator can look back at, kept in a ring so that memory does not grow with simulated time.
template <class T>
class History {
 public:
  explicit History(size_t capacity = 2) : ring_(std::max<size_t>(capacity, 2)) {}
  void push_back(const T& v) { ring_[count_++ % ring_.size()] = v; }
  const T& back() const { return ring_[(count_ - 1) % ring_.size()]; }
  // the value at time t, linearly interpolated between period starts, clamped to what is kept
  T At(double t, double h) const {
    const size_t oldest = count_ > ring_.size() ? count_ - ring_.size() : 0;
    if (t <= 0.0) return Get(oldest);
    const double x = t / h;
    const size_t i = std::max(oldest, std::min(static_cast<size_t>(x), count_ - 1));
    if (i + 1 >= count_) return back();
    const double f = std::max(0.0, x - static_cast<double>(i));
    return (1 - f) * Get(i) + f * Get(i + 1);
  }

 private:
  const T& Get(size_t i) const { return ring_[i % ring_.size()]; }
  std::vector<T> ring_;
  size_t count_ = 0;
};

class Run {
 public:
  Run(const world::Scenario& scenario, const robot::RobotModel& model,
      const OperatorProfile& profile, std::uint64_t seed, const DemonstratorConfig& config)
      : scenario_(scenario),
        model_(model),
        profile_(profile),
        seed_(seed),
        config_(config),
        h_(1.0 / config.setpoint_rate_hz),
        behaviour_(core::DeriveStream(seed, "demo", "behaviour")),
        tremor_(core::DeriveStream(seed, "demo", "tremor")) {
    core::RandomGenerator parameter_rng = core::DeriveStream(seed, "demo", "parameters");
    params_ = SampleOperatorParameters(profile, parameter_rng);
    world_ = scenario.world;
    positions_ = History<Eigen::Vector3d>(LookBack());
    widths_ = History<double>(LookBack());
  }

  Demonstration Execute() {
    Demonstration out;
    out.operator_parameters = params_;
    out.trace.metadata = Metadata();
    if (!Setup(&out.reason)) return Finish(std::move(out), false);
    dynamics_ = config_.operator_solver == "cvode"
                    ? std::make_unique<OperatorDynamics>(params_, h_, config_.ode)
                    : std::make_unique<OperatorDynamics>(params_, h_);
    if (config_.record_state) {
      // the state columns: the robot's joints and the movable objects, in world order
      for (const robot::ChainJoint& j : robot_->model().chain.joints()) {
        out.trace.joint_names.push_back(j.name);
      }
      for (const world::Object& o : world_.objects()) {
        if (o.movable()) out.trace.object_names.push_back(o.name);
      }
    }

    const double record_ratio = config_.setpoint_rate_hz / config_.sample_rate_hz;
    long long next_sample = 0;
    long long k = 0;
    BeginPhase(0.0);
    label_ = phase_.bo;
    group_ = phase_.group;
    bool stop_after_sample = false;
    for (;; ++k) {
      const double t = static_cast<double>(k) * h_;
      const Eigen::Isometry3d X_WT = robot_->ToolPose();
      positions_.push_back(X_WT.translation());
      widths_.push_back(robot_->GripperWidth());

      // 1. read the bowl; record a sample when one is due
      const std::array<double, 6> counts =
          QuantizeDeflection(config_.teach_bowl, dynamics_->Deflection());
      if (k ==
          static_cast<long long>(std::llround(static_cast<double>(next_sample) * record_ratio))) {
        Record(t, counts, X_WT, &out.trace);
        ++next_sample;
        if (stop_after_sample) break;
      }
      if (finished_ && t >= finish_until_) stop_after_sample = true;
      if (t > time_budget_) {
        out.reason = fmt::format(
            "t = {:.2f} s: the demonstration ran past its simulated-time budget of {:g} s ({} "
            "manipulations x {:g} s, manipulation_time_budget) in the {} of manipulation {}",
            t, time_budget_, scenario_.script().size(), config_.manipulation_time_budget,
            trace::BoName(phase_.bo),
            std::min<size_t>(manipulation_ + 1, scenario_.script().size()));
        return Finish(std::move(out), false);
      }

      // 2. the operator decides what to do over this period
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      if (!finished_ && !Decide(t, &u, &out.reason)) return Finish(std::move(out), false);

      // 3. the robot follows the bowl
      if (button_ != robot_button_) {
        robot_->CommandGripper(button_);
        robot_button_ = button_;
      }
      Eigen::Matrix<double, 6, 1> V_WT = Eigen::Matrix<double, 6, 1>::Zero();
      V_WT.tail<3>() = CommandedVelocity(config_.teach_bowl, counts);
      const robot::TeleopReport report = robot_->StepTeleop(V_WT, h_);
      if (report.status != robot::MotionStatus::kOk) {
        out.reason = fmt::format("t = {:.2f} s: the robot simulation failed ({}): {}", t,
                                 robot::MotionStatusName(report.status), report.reason);
        return Finish(std::move(out), false);
      }

      // 4. the hand on the bowl moves
      std::array<double, 6> w{};
      for (double& x : w) x = core::Normal(tremor_, 0.0, 1.0);
      const OdeStatus status = dynamics_->Advance(u, w);
      if (!status.ok) {
        out.reason = fmt::format("t = {:.2f} s: the operator ODE failed: {}", t, status.reason);
        return Finish(std::move(out), false);
      }
      const OdeStatistics s = dynamics_->statistics();
      ode_.steps += s.steps;
      ode_.rhs_evaluations += s.rhs_evaluations;
      ode_.jacobian_evaluations += s.jacobian_evaluations;
      ode_.error_test_failures += s.error_test_failures;
    }
    return Finish(std::move(out), true);
  }

 private:
  // ----- set-up --------------------------------------------------------------------------------

  bool Setup(std::string* reason) {
    for (const world::ManipulationConfig& m : scenario_.script()) {
      const world::Object& o = world_.GetObject(m.object);  // throws DataError for unknown names
      if (!o.movable()) throw DataError(fmt::format("script: '{}' is not movable", m.object));
    }
    robot::SimulationConfig sim = config_.simulation;
    sim.setpoint_rate_hz = config_.setpoint_rate_hz;
    // the budget in all, derived from the script; the robot's own ends a little later, so that
    // the demonstration's check (which names the phase) comes first
    time_budget_ =
        config_.manipulation_time_budget * static_cast<double>(scenario_.script().size());
    sim.time_budget = std::min(sim.time_budget, time_budget_ + 1.0);
    const robot::KinematicChain& chain = model_.chain;
    Eigen::VectorXd seed = chain.Clamp(Eigen::VectorXd::Zero(chain.num_joints()));
    if (!config_.ik_seed.empty()) {
      if (static_cast<int>(config_.ik_seed.size()) != chain.num_joints()) {
        throw ConfigError(fmt::format("ik_seed: expected {} values; got {}", chain.num_joints(),
                                      config_.ik_seed.size()));
      }
      seed = Eigen::Map<const Eigen::VectorXd>(config_.ik_seed.data(), chain.num_joints());
    }
    const world::Pose start = world::Pose::ToolDown(world_.manipulator().X_WT.position);
    const robot::IkResult ik = robot::SolveIk(model_, ToIsometry(start), seed);
    if (!ik.ok()) {
      *reason = fmt::format("the start pose ({:.3f}, {:.3f}, {:.3f}) has no IK solution: {}",
                            start.position.x(), start.position.y(), start.position.z(), ik.reason);
      return false;
    }
    robot_ = robot::SimulatedRobot::Create(model_, sim, ik.q);
    robot_button_ = false;
    // the tray, the containers and their compartment floors catch released parts; every movable
    // object is known to the robot from the start, so that a part released onto one lands on it
    for (const world::SurfaceBox& s : world::FixedSurfaces(world_)) {
      robot_->AddSupport(s.name, s.size, ToIsometry(s.X_WC));
    }
    for (const world::Object& o : world_.objects()) {
      if (o.movable()) AddToRobot(o);
    }
    return true;
  }

  trace::TraceMetadata Metadata() const {
    trace::TraceMetadata m;
    m.scenario = scenario_.name();
    m.seed = seed_;
    m.profile = profile_.name;
    m.robot = model_.name;
    m.sample_rate_hz = config_.sample_rate_hz;
    m.setpoint_rate_hz = config_.setpoint_rate_hz;
    m.versions = DemonstrationVersions();
    m.extra["generator"] =
        "rpd::demo::GenerateDemonstration (operator ODE on CVODE + Simbody PUMA)";
    nlohmann::json op = nlohmann::json::object();
    for (const auto& [name, value] : params_.Items()) op[name] = value;
    m.extra["operator"] = op;
    return m;
  }

  Demonstration Finish(Demonstration out, bool ok) {
    out.ok = ok;
    if (ok) out.reason.clear();
    out.simulated_time = robot_ ? robot_->time() : 0.0;
    out.robot_steps = robot_ ? robot_->num_steps() : 0;
    out.ode = ode_;
    nlohmann::json points = nlohmann::json::array();
    for (const Eigen::Vector3d& p : object_positions_) points.push_back({p.x(), p.y(), p.z()});
    out.trace.metadata.extra["object_positions"] = points;
    if (robot_) {
      for (const world::Object& o : world_.objects()) {
        if (!o.movable()) continue;
        out.final_object_poses[o.name] = ObjectPose(o);
      }
    }
    return out;
  }

  void Record(double t, const std::array<double, 6>& counts, const Eigen::Isometry3d& X_WT,
              trace::Trace* trace) const {
    trace::TraceSample s;
    s.t = t;
    s.bowl = counts;
    s.bowl_grip = button_ ? 1.0 : 0.0;
    s.p_WT = X_WT.translation();
    Eigen::Quaterniond q(X_WT.linear());
    q.normalize();
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();
    s.q_WT = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
    s.grip_width = robot_->GripperWidth();
    s.grip_counts = robot_->GripperCounts();
    s.label = label_;
    s.group = group_;
    if (!trace->joint_names.empty() || !trace->object_names.empty()) {
      const Eigen::VectorXd q = robot_->q();
      s.joint_positions.assign(q.data(), q.data() + q.size());
      s.object_poses.reserve(7 * trace->object_names.size());
      for (const std::string& name : trace->object_names) {
        const world::Pose p = ObjectPose(world_.GetObject(name));
        const Eigen::Quaterniond r = p.rotation.normalized();
        for (double v :
             {p.position.x(), p.position.y(), p.position.z(), r.w(), r.x(), r.y(), r.z()}) {
          s.object_poses.push_back(v);
        }
      }
    }
    trace->samples.push_back(s);
  }

  // ----- perception ----------------------------------------------------------------------------

  // the tool position the operator saw at time t (linear interpolation between periods)
  Eigen::Vector3d PositionAt(double t) const { return positions_.At(t, h_); }
  double WidthAt(double t) const { return widths_.At(t, h_); }
  // periods the operator looks back at: the perception delay, the stall window and a margin
  size_t LookBack() const {
    return static_cast<size_t>(std::ceil((params_.perception_delay + kStallTime + 0.5) / h_)) + 2;
  }

  // ----- phases --------------------------------------------------------------------------------

  static constexpr BoKind kStepBo[8] = {BoKind::kTransfer, BoKind::kApproach, BoKind::kGrip,
                                        BoKind::kDepart,   BoKind::kTransfer, BoKind::kApproach,
                                        BoKind::kUngrip,   BoKind::kDepart};

  double Jitter(double x, double fraction) {
    return x * core::Uniform(behaviour_, 1.0 - fraction, 1.0 + fraction);
  }
  double AimNoise() {
    const double s = params_.aim_error;
    return core::TruncatedNormal(behaviour_, 0.0, s, -2.0 * s, 2.0 * s);
  }
  Eigen::Vector3d Current() const { return positions_.back(); }
  // the highest TCP z up to `z_max` reachable with the tool down above p's xy, less the
  // workspace margin (bisection on the IK)
  double ReachableZ(const Eigen::Vector3d& p, double z_max) const {
    const Eigen::VectorXd seed = robot_->q();
    // reachable on the arm's current branch (teleoperation cannot flip the elbow or wrist)
    auto reachable = [&](double z) {
      const world::Pose X = world::Pose::ToolDown(Eigen::Vector3d(p.x(), p.y(), z));
      const robot::IkResult r = robot::SolveIk(model_, ToIsometry(X), seed);
      // (the waist and the flange may turn freely; shoulder and elbow must stay close, and so must
      // the wrist bend |q5|: with the tool pointing down the wrist is near its singularity, where
      // q4 and q6 trade angle freely and the nearest IK branch may differ from the arm's in q4 by
      // up to pi for the same pose, which is no branch change at all)
      if (!r.ok()) return false;
      const Eigen::VectorXd d = r.q - seed;
      const Eigen::Index n = d.size();
      for (Eigen::Index i = 1; i < std::min<Eigen::Index>(n, 3); ++i) {
        if (std::abs(d[i]) >= 1.5) return false;
      }
      return n <= 4 || std::abs(std::abs(r.q[4]) - std::abs(seed[4])) < 1.5;
    };
    const double z_top = z_max + config_.workspace_margin;
    if (reachable(z_top)) return z_max;
    double lo = p.z(), hi = z_top;
    if (!reachable(lo)) return p.z();
    for (int i = 0; i < 20; ++i) {
      const double mid = 0.5 * (lo + hi);
      (reachable(mid) ? lo : hi) = mid;
    }
    return std::max(p.z(), lo - config_.workspace_margin);
  }
  Eigen::Vector3d JawAxis() const {
    const Eigen::Vector3d c_T =
        model_.gripper ? model_.gripper->closing_axis_T : Eigen::Vector3d::UnitY();
    return robot_->ToolPose().linear() * c_T;
  }

  // the highest top face near the straight xy path a -> b (objects other than `except`)
  double HighestTopNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const std::string& except, double half_width) const {
    double top = -std::numeric_limits<double>::infinity();
    const double margin = config_.path_corridor + half_width;
    const Eigen::Vector2d a2 = a.head<2>(), b2 = b.head<2>();
    const int n = std::max(2, static_cast<int>(std::ceil((b2 - a2).norm() / 0.005)) + 1);
    for (const world::Object& o : world_.objects()) {
      if (o.name == except) continue;
      const world::Aabb box = world::ComputeAabb(o.shape, o.X_WO);
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector2d p = a2 + (b2 - a2) * (static_cast<double>(i) / (n - 1));
        if (p.x() >= box.min.x() - margin && p.x() <= box.max.x() + margin &&
            p.y() >= box.min.y() - margin && p.y() <= box.max.y() + margin) {
          top = std::max(top, box.max.z());
          break;
        }
      }
    }
    return top;
  }

  // Adds a movable object to the simulated robot's scene (a resting object is not a Simbody body
  // and costs no integrator time; the gripped one becomes one at the grasp).
  void AddToRobot(const world::Object& o) {
    robot::ObjectSpec spec;
    spec.name = o.name;
    if (o.shape.kind == world::Shape::Kind::kBox) {
      spec.shape = robot::ObjectShape::kBox;
      spec.size = o.shape.size;
    } else {
      spec.shape = robot::ObjectShape::kCylinder;
      spec.size = Eigen::Vector3d(2 * o.shape.radius, 2 * o.shape.radius, o.shape.height);
    }
    spec.mass = config_.object_mass;
    robot_->AddObject(spec, CentreFromBase(o.X_WO, o.shape.Height()));
  }

  // the pose of a movable object: simulated, or where the scenario put it (before the robot)
  world::Pose ObjectPose(const world::Object& o) const {
    if (!robot_) return scenario_.world.GetObject(o.name).X_WO;
    return BaseFromCentre(robot_->ObjectPose(o.name), o.shape.Height());
  }

  // refreshes the world model's movable objects from the simulation
  void SyncWorld() {
    for (const world::Object& o : std::vector<world::Object>(world_.objects())) {
      if (o.movable()) world_.MoveObject(o.name, ObjectPose(o));
    }
  }

  Phase MakePhase(int m, int step) {
    const world::ManipulationConfig& manip = scenario_.script()[m];
    Phase p;
    p.bo = kStepBo[step];
    p.group = m;
    p.step = step;
    const double v = params_.preferred_speed;
    const double v_vertical = v * params_.vertical_speed_factor;
    const double tol = params_.arrival_tolerance;
    switch (step) {
      case 0: {  // transfer to above the object
        SyncWorld();
        const world::Object& o = world_.GetObject(manip.object);
        geometry_.object = manip.object;
        geometry_.height = o.shape.Height();
        geometry_.pick_tcp =
            o.X_WO.position +
            Eigen::Vector3d(0, 0, config_.grasp_height_fraction * geometry_.height);
        geometry_.target_base = world::ManipulationTarget(world_, manip).position;
        object_positions_.push_back(geometry_.pick_tcp);
        p.aim = geometry_.pick_tcp +
                Eigen::Vector3d(AimNoise(), AimNoise(), Jitter(params_.approach_height, 0.2));
        // never so low that the approach would have to go up
        p.aim.z() = std::max(std::min(p.aim.z(), ReachableZ(p.aim, p.aim.z())),
                             geometry_.pick_tcp.z() + 0.5 * params_.approach_height);
        p.speed = Jitter(v, 0.15);
        p.one_axis = core::Bernoulli(behaviour_, params_.one_axis_probability);
        break;
      }
      case 1: {  // approach the object, centring the jaws on it (the operator sees both gaps)
        // the aim misses the grasp point, but not along the jaws' closing direction: the
        // operator centres the jaws on the part along it (the check before the grip measures
        // the same)
        p.jaw_axis = JawAxis().normalized();
        p.aim = geometry_.pick_tcp + Eigen::Vector3d(AimNoise(), AimNoise(), AimNoise());
        p.aim -= p.jaw_axis * p.jaw_axis.dot(p.aim - geometry_.pick_tcp);
        p.speed = Jitter(v_vertical, 0.15);
        break;
      }
      case 2:  // grip
      case 6:  // ungrip
        p.gripper = true;
        break;
      case 3: {  // depart to travel height
        SyncWorld();
        const world::Object& o = world_.GetObject(geometry_.object);
        const Eigen::Vector3d here = Current();
        const double offset = here.z() - o.X_WO.position.z();  // TCP above the object's base
        // the operator aligns the object (not the tool) with its target
        geometry_.place_tcp = geometry_.target_base + (here - o.X_WO.position);
        const world::Aabb box = world::ComputeAabb(o.shape, o.X_WO);
        const double half_width = 0.5 * (box.max - box.min).head<2>().maxCoeff();
        const double top = HighestTopNear(here, geometry_.place_tcp, geometry_.object, half_width);
        const double a_h = Jitter(params_.approach_height, 0.2);
        // as high as the clearance asks, but within what the arm reaches with the tool down
        const double wanted = std::max({top + config_.travel_clearance + offset,
                                        geometry_.place_tcp.z() + a_h, here.z() + a_h});
        // at least a short lift even where the branch check finds no more room: the operator
        // always lifts a gripped part off its support before moving it (a depart the arm cannot
        // make ends by the stall rule)
        p.aim = Eigen::Vector3d(
            here.x(), here.y(),
            std::max(std::min(wanted, ReachableZ(here, wanted)), here.z() + config_.minimum_lift));
        travel_z_ = std::max(std::min(wanted, ReachableZ(geometry_.place_tcp, wanted)),
                             geometry_.place_tcp.z() + config_.release_gap + 2.0 * tol +
                                 0.5 * params_.approach_height);
        p.speed = Jitter(v_vertical, 0.15);
        break;
      }
      case 4:  // transfer to above the target
        object_positions_.push_back(geometry_.place_tcp);
        p.aim = Eigen::Vector3d(geometry_.place_tcp.x() + AimNoise(),
                                geometry_.place_tcp.y() + AimNoise(), travel_z_);
        p.speed = Jitter(v, 0.15);
        p.one_axis = core::Bernoulli(behaviour_, params_.one_axis_probability);
        break;
      case 5: {  // approach the target: stop just above the rest height (never below it)
        const double gap = config_.release_gap + tol + std::abs(AimNoise());
        p.aim = geometry_.place_tcp + Eigen::Vector3d(AimNoise(), AimNoise(), gap);
        p.speed = Jitter(v_vertical, 0.15);
        break;
      }
      case 7:  // depart up from the released object
        p.aim = Current() + Eigen::Vector3d(0, 0, Jitter(params_.approach_height, 0.2));
        p.aim.z() = std::min(p.aim.z(), ReachableZ(p.aim, p.aim.z()));
        p.speed = Jitter(v_vertical, 0.15);
        break;
      default:
        RPD_DEMAND(false, "MakePhase: step out of range");
    }
    return p;
  }

  void BeginPhase(double t) {
    phase_ = MakePhase(manipulation_, step_);
    stage_ = Stage::kWaiting;
    phase_start_ = t;
    const double r = params_.reaction_time;
    double wait = core::TruncatedNormal(behaviour_, r, 0.3 * r, 0.3 * r, 3.0 * r);
    if (core::Bernoulli(behaviour_, params_.pause_probability) && params_.pause_duration > 0.0) {
      wait += std::min(5.0 * params_.pause_duration,
                       core::Exponential(behaviour_, 1.0 / params_.pause_duration));
    }
    wait_until_ = t + wait;
    axis_cursor_ = 0;
  }

  // the operator's decision at time t: the intended deflection over the next period
  bool Decide(double t, Eigen::Vector3d* u, std::string* reason) {
    const double tau = params_.perception_delay;
    if (t - phase_start_ > config_.phase_timeout) {
      const Eigen::Vector3d p = Current();
      *reason = fmt::format(
          "t = {:.2f} s: {} of manipulation {} ({}) did not finish within {} s (tool at "
          "({:.4f}, {:.4f}, {:.4f}), aim ({:.4f}, {:.4f}, {:.4f}))",
          t, trace::BoName(phase_.bo), manipulation_ + 1, scenario_.script()[manipulation_].object,
          config_.phase_timeout, p.x(), p.y(), p.z(), phase_.aim.x(), phase_.aim.y(),
          phase_.aim.z());
      return false;
    }
    if (stage_ == Stage::kWaiting) {
      if (t < wait_until_) return true;
      if (phase_.bo == BoKind::kGrip) {
        // a last look at the jaws: if they drifted off centre, align again first
        const Eigen::Vector3d off = geometry_.pick_tcp - PositionAt(t - tau);
        if (std::abs(off.dot(JawAxis())) > config_.jaw_alignment) {
          if (++alignments_ > config_.max_alignments) {
            *reason = fmt::format(
                "t = {:.2f} s: the jaws drifted off centre of {} again after {} alignments "
                "(max_alignments) in manipulation {}",
                t, geometry_.object, config_.max_alignments, manipulation_ + 1);
            return false;
          }
          step_ = 1;
          BeginPhase(t);
          return true;
        }
        alignments_ = 0;
      }
      stage_ = Stage::kActive;
      label_ = phase_.bo;
      group_ = phase_.group;
      active_since_ = t;
      axis_scale_.fill(1.0);
      last_sign_.fill(0);
      axis_tolerance_.fill(params_.arrival_tolerance);
      if (phase_.jaw_axis.squaredNorm() > 0.0) AlignWithJaws();
      if (phase_.gripper) button_ = phase_.bo == BoKind::kGrip;
      if (phase_.one_axis) {
        const Eigen::Vector3d e = (phase_.aim - PositionAt(t - tau)).cwiseAbs();
        axis_order_ = {0, 1, 2};
        std::stable_sort(axis_order_.begin(), axis_order_.end(),
                         [&](int a, int b) { return e[a] > e[b]; });
      }
    }
    if (stage_ == Stage::kHesitating) {
      if (t < hesitate_until_) return true;
      stage_ = Stage::kActive;
    }

    if (phase_.gripper) {
      // done when the operator sees that the jaws have stopped
      const double seen = t - tau;
      if (seen < active_since_ + 0.1) return true;
      if (std::abs(WidthAt(seen) - WidthAt(seen - 0.05)) > 1e-7) return true;
      const std::optional<std::string> held = robot_->GrippedObject();
      if (phase_.bo == BoKind::kGrip && held != geometry_.object) {
        const Eigen::Vector3d p = Current();
        const Eigen::Vector3d o = ObjectPose(world_.GetObject(geometry_.object)).position;
        *reason = fmt::format(
            "t = {:.2f} s: the grip of manipulation {} caught {} instead of {} (tool at ({:.4f}, "
            "{:.4f}, {:.4f}), object base at ({:.4f}, {:.4f}, {:.4f}))",
            t, manipulation_ + 1, held ? "'" + *held + "'" : "nothing", geometry_.object, p.x(),
            p.y(), p.z(), o.x(), o.y(), o.z());
        return false;
      }
      return NextPhase(t);
    }

    // a motion: perceive, decide whether arrived, else drive toward the aim
    if (phase_.jaw_axis.squaredNorm() > 0.0) AlignWithJaws();  // the jaws turn as the arm moves
    const double tol = params_.arrival_tolerance;
    const Eigen::Vector3d seen = PositionAt(t - tau);
    const Eigen::Vector3d seen_velocity = (seen - PositionAt(t - tau - 0.1)) / 0.1;
    const Eigen::Vector3d seen_error = phase_.aim - seen;
    bool arrived = seen_error.norm() < tol && seen_velocity.norm() < config_.still_speed;
    // ... and stays there: what the operator sees is tau old, so the drift since must be small
    for (int a = 0; a < 3; ++a) {
      arrived = arrived && std::abs(seen_error[a]) < axis_tolerance_[a] &&
                std::abs(seen_velocity[a]) * tau < 0.5 * axis_tolerance_[a];
    }
    if (arrived) return NextPhase(t);
    // the arm does not go further (workspace or joint limit): after a departure or transfer has
    // made no progress for a while, the operator accepts where it is
    if ((phase_.bo == BoKind::kDepart || phase_.bo == BoKind::kTransfer) &&
        t - active_since_ > kStallTime + tau &&
        (seen - PositionAt(t - tau - kStallTime)).norm() < 0.001 &&
        (seen - PositionAt(t - tau - 0.5 * kStallTime)).norm() < 0.001) {
      return NextPhase(t);
    }
    if (core::Bernoulli(behaviour_, params_.hesitation_rate * h_) &&
        params_.hesitation_duration > 0.0) {
      stage_ = Stage::kHesitating;
      hesitate_until_ =
          t +
          std::clamp(core::Exponential(behaviour_, 1.0 / params_.hesitation_duration), 0.1, 3.0);
      return true;
    }
    // overshoot and correction: an axis whose error changed sign was overshot; the operator
    // moves it more carefully from then on
    for (int a = 0; a < 3; ++a) {
      if (std::abs(seen_error[a]) < 0.5 * axis_tolerance_[a]) continue;
      const int sign = seen_error[a] > 0 ? 1 : -1;
      if (last_sign_[a] != 0 && sign != last_sign_[a]) axis_scale_[a] *= kCorrectionFactor;
      last_sign_[a] = sign;
    }
    const Eigen::Vector3d predicted = seen + params_.prediction * tau * seen_velocity;
    Eigen::Vector3d e = phase_.aim - predicted;
    if (phase_.one_axis) {
      while (axis_cursor_ < 3 && std::abs(seen_error[axis_order_[axis_cursor_]]) <
                                     axis_tolerance_[axis_order_[axis_cursor_]]) {
        ++axis_cursor_;
      }
      if (axis_cursor_ < 3) {
        const int a = axis_order_[axis_cursor_];
        const double ea = e[a];
        e.setZero();
        e[a] = ea;
      }
    }
    for (int a = 0; a < 3; ++a) {
      if (std::abs(e[a]) < 0.5 * axis_tolerance_[a]) e[a] = 0.0;
    }
    const double distance = e.norm();
    if (distance == 0.0) return true;
    const Eigen::Vector3d v =
        e / distance * std::min(params_.position_gain * distance, phase_.speed);
    for (int a = 0; a < 3; ++a) {
      if (e[a] == 0.0) continue;
      const double nudge = config_.nudge_speed * axis_scale_[a];
      const double va = std::abs(v[a]) * axis_scale_[a];
      (*u)[a] = DeflectionForSpeed(
          config_.teach_bowl, std::copysign(std::max(va, nudge), e[a]) * params_.gain_mismatch);
    }
    return true;
  }

  // A grasp approach follows the jaws as they are now: the aim moves onto the grasp point along
  // their closing direction, and every world axis with a share of that direction gets a
  // tolerance that keeps the offset along the jaws within jaw_alignment when each axis is within
  // its own (a tilted jaw axis mixes y and z: aligning y alone left the z error in the offset
  // the check before the grip measures, and the operator aligned again and again).
  void AlignWithJaws() {
    const Eigen::Vector3d jaw = JawAxis().normalized();
    phase_.aim -= jaw * jaw.dot(phase_.aim - geometry_.pick_tcp);
    phase_.jaw_axis = jaw;
    const double l1 = jaw.cwiseAbs().sum();
    for (int a = 0; a < 3; ++a) {
      axis_tolerance_[a] = std::abs(jaw[a]) > kJawAxisShare
                               ? std::min(params_.arrival_tolerance, config_.jaw_alignment / l1)
                               : params_.arrival_tolerance;
    }
  }

  bool NextPhase(double t) {
    if (phase_.bo == BoKind::kUngrip && robot_->GrippedObject()) {
      return true;  // still holding: wait for the release
    }
    ++step_;
    if (step_ == 8) {
      step_ = 0;
      ++manipulation_;
    }
    if (manipulation_ >= static_cast<int>(scenario_.script().size())) {
      finished_ = true;
      const double r = params_.reaction_time;
      finish_until_ = t + core::TruncatedNormal(behaviour_, r, 0.3 * r, 0.3 * r, 3.0 * r);
      return true;
    }
    BeginPhase(t);
    return true;
  }

  const world::Scenario& scenario_;
  const robot::RobotModel& model_;
  const OperatorProfile& profile_;
  std::uint64_t seed_;
  const DemonstratorConfig& config_;
  double h_;
  core::RandomGenerator behaviour_;
  core::RandomGenerator tremor_;
  OperatorParameters params_;
  world::World world_;
  std::unique_ptr<robot::SimulatedRobot> robot_;
  std::unique_ptr<OperatorDynamics> dynamics_;
  OdeStatistics ode_;

  History<Eigen::Vector3d> positions_;  // tool position at every period start (LookBack())
  History<double> widths_;              // jaw width at every period start
  std::vector<Eigen::Vector3d> object_positions_;  // pick / place TCP points (sidecar)

  int manipulation_ = 0;
  int step_ = 0;
  Phase phase_;
  ManipulationGeometry geometry_;
  double travel_z_ = 0.0;
  Stage stage_ = Stage::kWaiting;
  double phase_start_ = 0.0, wait_until_ = 0.0, hesitate_until_ = 0.0, active_since_ = 0.0;
  std::array<int, 3> axis_order_ = {0, 1, 2};
  std::array<double, 3> axis_scale_ = {1.0, 1.0, 1.0};      // overshoot corrections
  std::array<int, 3> last_sign_ = {0, 0, 0};                // sign of each axis' error
  std::array<double, 3> axis_tolerance_ = {0.0, 0.0, 0.0};  // m
  int axis_cursor_ = 0;
  bool button_ = false, robot_button_ = false;
  BoKind label_ = BoKind::kTransfer;
  int group_ = 0;
  bool finished_ = false;
  double finish_until_ = 0.0;
  double time_budget_ = 0.0;  // s of simulated time in all (manipulation_time_budget)
  int alignments_ = 0;        // re-centrings before the coming grip
};

}  // namespace

OdeSolverConfig DefaultOperatorOde() {
  OdeSolverConfig c;
  c.method = "adams";
  // non-stiff (the fastest mode is the tremor, ~10 Hz) and restarted every period: functional
  // iteration avoids a finite-difference Jacobian and an LU factorization per restart
  c.nonlinear_solver = "fixed_point";
  // deflections are fractions of full travel and the bowl reads them in counts of 2e-3: these
  // keep the global error within a tenth of a count (tests/demo/operator_test.cc); 1e-5 / 1e-7
  // cost 25 % more CVODE steps for nothing the trace can show
  c.relative_tolerance = 1e-4;
  c.absolute_tolerance = 1e-6;
  return c;
}

robot::SimulationConfig DefaultDemonstrationSimulation() { return robot::SimulationConfig{}; }

Demonstration GenerateDemonstration(const world::Scenario& scenario, const robot::RobotModel& robot,
                                    const OperatorProfile& profile, std::uint64_t seed,
                                    const DemonstratorConfig& config) {
  if (!(config.sample_rate_hz > 0.0) || config.sample_rate_hz > config.setpoint_rate_hz) {
    throw ConfigError(
        fmt::format("sample_rate_hz: expected a rate in (0, setpoint_rate_hz = {}]; got {}",
                    config.setpoint_rate_hz, config.sample_rate_hz));
  }
  if (config.operator_solver != "exact" && config.operator_solver != "cvode") {
    throw ConfigError(fmt::format("operator_solver: expected one of [exact, cvode]; got '{}'",
                                  config.operator_solver));
  }
  if (!(config.setpoint_rate_hz > 0.0)) {
    throw ConfigError(
        fmt::format("setpoint_rate_hz: expected a positive rate; got {}", config.setpoint_rate_hz));
  }
  Run run(scenario, robot, profile, seed, config);
  return run.Execute();
}

world::World FinalWorld(const world::Scenario& scenario, const Demonstration& demonstration,
                        std::map<std::string, double>* drop_heights) {
  world::World w = scenario.world;
  std::vector<std::string> moved;
  for (const auto& [name, X_WO] : demonstration.final_object_poses) {
    const world::Object& o = w.GetObject(name);
    if ((o.X_WO.position - X_WO.position).norm() < 1e-9) continue;
    w.MoveObject(name, X_WO);
    moved.push_back(name);
  }
  // lowest first, so that a stacked part falls onto its final support
  std::sort(moved.begin(), moved.end(), [&](const std::string& a, const std::string& b) {
    return w.GetObject(a).X_WO.position.z() < w.GetObject(b).X_WO.position.z();
  });
  for (const std::string& name : moved) {
    const double z0 = w.GetObject(name).X_WO.position.z();
    world::DropObject(w, name);
    if (drop_heights) (*drop_heights)[name] = z0 - w.GetObject(name).X_WO.position.z();
  }
  return w;
}

std::vector<std::string> CheckScriptOutcome(const world::Scenario& scenario,
                                            const world::World& final_world,
                                            double position_tolerance) {
  std::vector<std::string> problems;
  world::World expected = scenario.world;
  for (size_t i = 0; i < scenario.script().size(); ++i) {
    const world::ManipulationConfig& m = scenario.script()[i];
    const world::PickAndPlaceResult r =
        world::PickAndPlace(expected, m.object, world::ManipulationTarget(expected, m));
    if (!r.ok) {
      problems.push_back(fmt::format("manipulation {} ({}): the script itself fails: {}", i + 1,
                                     m.object, r.reason));
      return problems;
    }
  }
  auto relations_of = [](const world::World& w, const std::string& name) {
    std::vector<std::string> rel;
    for (const world::CompartmentRef& c : w.Compartments()) {
      if (world::IsIn(w, name, c.compartment->name))
        rel.push_back("in(" + c.compartment->name + ")");
    }
    for (const world::Object& o : w.objects()) {
      if (o.name != name && world::IsOn(w, name, o.name)) rel.push_back("on(" + o.name + ")");
    }
    return rel;
  };
  std::vector<std::string> checked;
  for (const world::ManipulationConfig& m : scenario.script()) {
    if (std::find(checked.begin(), checked.end(), m.object) != checked.end()) continue;
    checked.push_back(m.object);
    const std::vector<std::string> want = relations_of(expected, m.object);
    const std::vector<std::string> got = relations_of(final_world, m.object);
    if (want != got) {
      problems.push_back(fmt::format("{}: expected relations [{}]; got [{}]", m.object,
                                     fmt::join(want, ", "), fmt::join(got, ", ")));
    }
    const Eigen::Vector3d d =
        final_world.GetObject(m.object).X_WO.position - expected.GetObject(m.object).X_WO.position;
    if (d.head<2>().norm() > position_tolerance) {
      problems.push_back(fmt::format("{}: ends {:.1f} mm from its scripted position", m.object,
                                     1000.0 * d.head<2>().norm()));
    }
  }
  return problems;
}

std::uint64_t DemonstrationSeed(std::uint64_t batch_seed, int index) {
  return core::DeriveSeed(batch_seed, fmt::format("demo/{}", index), "seed");
}

std::map<std::string, std::string> DemonstrationVersions() {
  std::map<std::string, std::string> v;
  for (const auto& [name, value] : core::CoreProvenance()) v[name] = value;
  for (const auto& [name, value] : robot::LibraryVersions()) v[name] = value;
  v["sundials"] = SundialsVersion();
  return v;
}

}  // namespace rpd::demo
