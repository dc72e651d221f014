// Compiled as C++17 without NDEBUG (framework/robot/CMakeLists.txt): it includes Simbody.
#include "framework/robot/simulated_robot.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/Cholesky>

#include "framework/core/error.h"
#include "framework/robot/inverse_kinematics.h"

namespace rpd::robot {

const char* MotionStatusName(MotionStatus status) {
  switch (status) {
    case MotionStatus::kOk:
      return "ok";
    case MotionStatus::kUnreachable:
      return "unreachable";
    case MotionStatus::kNotSettled:
      return "not_settled";
    case MotionStatus::kSimulationFailed:
      return "simulation_failed";
    case MotionStatus::kStalled:
      return "stalled";
    case MotionStatus::kBudgetExceeded:
      return "budget_exceeded";
  }
  return "?";
}

void SimulationConfig::Validate() const {
  const auto& names = IntegratorNames();
  if (std::find(names.begin(), names.end(), integrator) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw ConfigError(fmt::format("integrator: expected one of [{}]; got '{}'", list, integrator));
  }
  auto positive = [](const char* field, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw ConfigError(fmt::format("{}: expected a positive number; got {}", field, v));
    }
  };
  auto non_negative = [](const char* field, double v) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
      throw ConfigError(fmt::format("{}: expected a number >= 0; got {}", field, v));
    }
  };
  if (servo_type != "computed_torque" && servo_type != "pd_gravity") {
    throw ConfigError(fmt::format(
        "servo_type: expected one of [computed_torque, pd_gravity]; got '{}'", servo_type));
  }
  positive("accuracy", accuracy);
  non_negative("fixed_step", fixed_step);
  positive("setpoint_rate_hz", setpoint_rate_hz);
  non_negative("gravity", gravity);
  positive("servo_bandwidth_hz", servo_bandwidth_hz);
  non_negative("servo_damping_ratio", servo_damping_ratio);
  positive("stop_frequency_hz", stop_frequency_hz);
  non_negative("stop_damping_ratio", stop_damping_ratio);
  non_negative("dls_damping", dls_damping);
  non_negative("cartesian_gain", cartesian_gain);
  non_negative("settle_time", settle_time);
  non_negative("settle_tolerance", settle_tolerance);
  if (!(move_time_factor >= 1.0) || !std::isfinite(move_time_factor)) {
    throw ConfigError(
        fmt::format("move_time_factor: expected a number >= 1; got {}", move_time_factor));
  }
  non_negative("move_time_margin", move_time_margin);
  if (max_slowdowns < 0) {
    throw ConfigError(fmt::format("max_slowdowns: expected a number >= 0; got {}", max_slowdowns));
  }
  positive("time_budget", time_budget);
  positive("max_steps_per_second", max_steps_per_second);
  if (integrator == "SemiExplicitEuler" && fixed_step <= 0.0) {
    throw ConfigError("fixed_step: SemiExplicitEuler needs fixed_step > 0");
  }
}

TrapezoidProfile TrapezoidProfile::Make(double v_max, double a_max) {
  RPD_DEMAND(v_max > 0.0 && a_max > 0.0, "trapezoid profile needs positive limits");
  TrapezoidProfile p;
  p.a_max = a_max;
  if (v_max * v_max / a_max >= 1.0) {
    // triangular: accelerate to the middle, then decelerate
    p.t_accel = std::sqrt(1.0 / a_max);
    p.v_max = a_max * p.t_accel;
    p.t_cruise = 0.0;
  } else {
    p.v_max = v_max;
    p.t_accel = v_max / a_max;
    p.t_cruise = (1.0 - v_max * p.t_accel) / v_max;
  }
  p.duration = 2.0 * p.t_accel + p.t_cruise;
  return p;
}

double TrapezoidProfile::Position(double t) const {
  if (t <= 0.0) return 0.0;
  if (t >= duration) return 1.0;
  const double s_accel = 0.5 * a_max * t_accel * t_accel;
  if (t < t_accel) return 0.5 * a_max * t * t;
  if (t < t_accel + t_cruise) return s_accel + v_max * (t - t_accel);
  const double td = duration - t;
  return std::clamp(1.0 - 0.5 * a_max * td * td, 0.0, 1.0);
}

double TrapezoidProfile::Velocity(double t) const {
  if (t <= 0.0 || t >= duration) return 0.0;
  if (t < t_accel) return a_max * t;
  if (t < t_accel + t_cruise) return v_max;
  return a_max * (duration - t);
}

namespace {

SimTK::Vec3 ToVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

SimTK::Rotation ToRotation(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return SimTK::Rotation(SimTK::Quaternion(q.w(), q.x(), q.y(), q.z()));
}

SimTK::Transform ToTransform(const Eigen::Isometry3d& X) {
  return SimTK::Transform(ToRotation(X.linear()), ToVec3(X.translation()));
}

Eigen::Isometry3d FromTransform(const SimTK::Transform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = X.R()[r][c];
    out.translation()[r] = X.p()[r];
  }
  return out;
}

SimTK::MassProperties ToMassProperties(const Inertial& in) {
  const Eigen::Matrix3d I = InertiaAboutOrigin(in);
  return SimTK::MassProperties(
      in.mass, ToVec3(in.p_BCm),
      SimTK::Inertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
}

Inertial ObjectInertial(const ObjectSpec& spec) {
  Inertial in;
  in.mass = spec.mass;
  const Eigen::Vector3d& s = spec.size;
  if (spec.shape == ObjectShape::kBox) {
    in.I_Cm_B.diagonal() << spec.mass / 12.0 * (s.y() * s.y() + s.z() * s.z()),
        spec.mass / 12.0 * (s.x() * s.x() + s.z() * s.z()),
        spec.mass / 12.0 * (s.x() * s.x() + s.y() * s.y());
  } else {
    const double r = 0.5 * s.x(), h = s.z();
    const double ixx = spec.mass * (3.0 * r * r + h * h) / 12.0;
    in.I_Cm_B.diagonal() << ixx, ixx, 0.5 * spec.mass * r * r;
  }
  return in;
}

// half extent of an object along the unit direction d (expressed in the object frame)
double HalfExtentAlong(const ObjectSpec& spec, const Eigen::Vector3d& d_O) {
  if (spec.shape == ObjectShape::kBox) {
    return 0.5 * (std::abs(d_O.x()) * spec.size.x() + std::abs(d_O.y()) * spec.size.y() +
                  std::abs(d_O.z()) * spec.size.z());
  }
  const double axial = std::abs(d_O.z());
  return 0.5 * spec.size.x() * std::sqrt(std::max(0.0, 1.0 - axial * axial)) +
         0.5 * spec.size.z() * axial;
}

// the joint servo: PD on a first-order-hold set-point plus gravity compensation, evaluated at
// every integrator stage; the set-point [t0, q_sp (n), qdot_sp (n)] is a discrete state variable
class ServoForce : public SimTK::Force::Custom::Implementation {
 public:
  // computed_torque: τ = M(q) (kp e + kd ė) + g(q) with scalar gains; otherwise τ = kp e + kd ė +
  // g(q) with per-joint gains
  ServoForce(const SimTK::GeneralForceSubsystem& forces,
             const SimTK::SimbodyMatterSubsystem& matter, std::vector<SimTK::MobilizedBody> arm,
             const KinematicChain* chain, Eigen::VectorXd kp, Eigen::VectorXd kd,
             Eigen::Vector3d g_W, bool enabled, bool computed_torque, Eigen::VectorXd effort_limit)
      : forces_(forces),
        matter_(matter),
        arm_(std::move(arm)),
        chain_(chain),
        kp_(std::move(kp)),
        kd_(std::move(kd)),
        g_W_(g_W),
        enabled_(enabled),
        computed_torque_(computed_torque),
        effort_limit_(std::move(effort_limit)) {}

  void realizeTopology(SimTK::State& state) const override {
    const int n = chain_->num_joints();
    index_ = forces_.allocateDiscreteVariable(
        state, SimTK::Stage::Dynamics,
        new SimTK::Value<SimTK::Vector>(SimTK::Vector(2 * n + 1, 0.0)));
  }

  SimTK::DiscreteVariableIndex index() const { return index_; }
  void set_payload(const Inertial& payload) { payload_ = payload; }

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const override {
    if (!enabled_) return;
    const int n = chain_->num_joints();
    const SimTK::Vector& sp =
        SimTK::Value<SimTK::Vector>::downcast(forces_.getDiscreteVariable(state, index_)).get();
    const double dt = state.getTime() - sp[0];
    // scratch buffers (the force is evaluated at every integrator stage: no allocations there)
    Eigen::VectorXd& q = q_;
    Eigen::VectorXd& a = a_;
    q.resize(n);
    a.resize(n);
    for (int i = 0; i < n; ++i) q[i] = arm_[i].getOneQ(state, SimTK::MobilizerQIndex(0));
    const Eigen::VectorXd g = chain_->CalcGravityCompensation(q, g_W_, payload_);
    for (int i = 0; i < n; ++i) {
      const double u = arm_[i].getOneU(state, SimTK::MobilizerUIndex(0));
      const double q_ref = sp[1 + i] + sp[1 + n + i] * dt;
      a[i] = kp_[i] * (q_ref - q[i]) + kd_[i] * (sp[1 + n + i] - u);
    }
    if (computed_torque_) {
      a_all_.resize(state.getNU());
      a_all_ = 0.0;
      for (int i = 0; i < n; ++i) a_all_[arm_[i].getFirstUIndex(state)] = a[i];
      matter_.multiplyByM(state, a_all_, Ma_);
      for (int i = 0; i < n; ++i) a[i] = Ma_[arm_[i].getFirstUIndex(state)];
    }
    for (int i = 0; i < n; ++i) {
      double tau = a[i] + g[i];
      if (effort_limit_[i] > 0.0) tau = std::clamp(tau, -effort_limit_[i], effort_limit_[i]);
      arm_[i].applyOneMobilityForce(state, SimTK::MobilizerUIndex(0), tau, mobility_forces);
    }
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  const SimTK::GeneralForceSubsystem& forces_;
  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<SimTK::MobilizedBody> arm_;
  const KinematicChain* chain_;
  Eigen::VectorXd kp_, kd_;
  Eigen::Vector3d g_W_;
  bool enabled_;
  bool computed_torque_;
  Inertial payload_;
  Eigen::VectorXd effort_limit_;  // per joint, N·m or N; 0: not clamped
  mutable SimTK::DiscreteVariableIndex index_;
  mutable Eigen::VectorXd q_, a_;
  mutable SimTK::Vector a_all_, Ma_;
};

// the joint stops: for each joint with finite limits a one-sided linear spring-damper beyond
// either limit, f = -k x - c q̇ (x the violation), never pulling the joint back into the stop
// (f <= 0 beyond the upper limit, >= 0 beyond the lower), with potential energy ½ k x². (Simbody's
// MobilityLinearStop damps with k x (1 + d q̇), Hunt–Crossley-like: its damping vanishes with the
// penetration, so no d makes it a damping ratio; README.md.)
class StopForce : public SimTK::Force::Custom::Implementation {
 public:
  struct Stop {
    SimTK::MobilizedBody body;
    double lower, upper, k, c;
  };
  explicit StopForce(std::vector<Stop> stops) : stops_(std::move(stops)) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const override {
    for (const Stop& s : stops_) {
      const double q = s.body.getOneQ(state, SimTK::MobilizerQIndex(0));
      if (q <= s.upper && q >= s.lower) continue;
      const double u = s.body.getOneU(state, SimTK::MobilizerUIndex(0));
      double f = 0.0;
      if (q > s.upper) f = std::min(0.0, -s.k * (q - s.upper) - s.c * u);
      if (q < s.lower) f = std::max(0.0, -s.k * (q - s.lower) - s.c * u);
      s.body.applyOneMobilityForce(state, SimTK::MobilizerUIndex(0), f, mobility_forces);
    }
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
    double e = 0.0;
    for (const Stop& s : stops_) {
      const double q = s.body.getOneQ(state, SimTK::MobilizerQIndex(0));
      const double x = q > s.upper ? q - s.upper : (q < s.lower ? q - s.lower : 0.0);
      e += 0.5 * s.k * x * x;
    }
    return e;
  }

 private:
  std::vector<Stop> stops_;
};

// do two rectangles in the horizontal plane overlap (by more than 1e-9 m)? Each: centre c, unit
// axes a (columns), half lengths h
bool RectanglesOverlap(const Eigen::Vector2d& c1, const Eigen::Matrix2d& a1,
                       const Eigen::Vector2d& h1, const Eigen::Vector2d& c2,
                       const Eigen::Matrix2d& a2, const Eigen::Vector2d& h2) {
  const Eigen::Vector2d d = c2 - c1;
  for (const Eigen::Matrix2d* axes : {&a1, &a2}) {
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector2d n = axes->col(k);
      const double r1 = h1.x() * std::abs(a1.col(0).dot(n)) + h1.y() * std::abs(a1.col(1).dot(n));
      const double r2 = h2.x() * std::abs(a2.col(0).dot(n)) + h2.y() * std::abs(a2.col(1).dot(n));
      if (std::abs(d.dot(n)) >= r1 + r2 - 1e-9) return false;
    }
  }
  return true;
}

Eigen::Vector3d PoseRotationError(const Eigen::Isometry3d& X_a, const Eigen::Isometry3d& X_b) {
  return RotationError(X_a.linear(), X_b.linear());
}

// exp(A) of a 3x3 matrix by scaling and squaring with a Taylor series (degree 14 at a norm below
// 1/2: truncation error below 1e-17 relative)
Eigen::Matrix3d Exp3(const Eigen::Matrix3d& A) {
  const double norm = A.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.5) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const Eigen::Matrix3d B = A / std::ldexp(1.0, squarings);
  Eigen::Matrix3d term = Eigen::Matrix3d::Identity(), sum = Eigen::Matrix3d::Identity();
  for (int k = 1; k <= 14; ++k) {
    term = term * B / k;
    sum += term;
  }
  for (int k = 0; k < squarings; ++k) sum = sum * sum;
  return sum;
}

// The propagator of one joint over a step h under x'' = -P x - D x' + f with f constant: the
// first two rows of exp([[0, 1, 0], [-P, -D, 1], [0, 0, 0]] h), applied to (x, x', f).
struct Propagator {
  double P = -1.0, D = -1.0, h = -1.0;  // what it was computed for
  Eigen::Matrix<double, 2, 3> E = Eigen::Matrix<double, 2, 3>::Zero();
  void Update(double P_, double D_, double h_) {
    if (P_ == P && D_ == D && h_ == h) return;
    P = P_;
    D = D_;
    h = h_;
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    A(0, 1) = 1.0;
    A(1, 0) = -P;
    A(1, 1) = -D;
    A(1, 2) = 1.0;
    E = Exp3(A * h).topRows<2>();
  }
};

}  // namespace

struct SupportRecord {
  std::string name;
  Eigen::Vector3d size;
  Eigen::Isometry3d X_WS;
};

struct ObjectRecord {
  ObjectSpec spec;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  // pose while it rests
  Eigen::Isometry3d X_TO = Eigen::Isometry3d::Identity();  // pose in the tool frame while gripped
};

class SimulatedRobot::Impl {
 public:
  Impl(const RobotModel& model, const SimulationConfig& config)
      : model_(model), config_(config), n_(model.chain.num_joints()) {}

  // ----- building -----------------------------------------------------------------------------

  void Build(const Eigen::VectorXd& q, const Eigen::VectorXd& u, double t) {
    const KinematicChain& chain = model_.chain;
    // tear down an earlier system in dependency order: handles and the integrator first
    integ_.reset();
    own_state_ = SimTK::State();
    guard_valid_ = false;
    payload_body_.reset();
    arm_.clear();
    servo_ = nullptr;
    forces_.reset();
    matter_.reset();
    system_.reset();
    system_ = std::make_unique<SimTK::MultibodySystem>();
    matter_ = std::make_unique<SimTK::SimbodyMatterSubsystem>(*system_);
    forces_ = std::make_unique<SimTK::GeneralForceSubsystem>(*system_);
    if (config_.gravity > 0.0) {
      SimTK::Force::UniformGravity(*forces_, *matter_, SimTK::Vec3(0, 0, -config_.gravity));
    }
    SimTK::MobilizedBody parent = matter_->Ground();
    for (int i = 0; i < n_; ++i) {
      const ChainJoint& j = chain.joint(i);
      // rotate both mobilizer frames so that the URDF axis becomes the pin's Z / the slider's X
      const Eigen::Vector3d native =
          j.type == JointType::kRevolute ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
      Eigen::Isometry3d X_JA = Eigen::Isometry3d::Identity();
      X_JA.linear() = Eigen::Quaterniond::FromTwoVectors(native, j.axis).toRotationMatrix();
      const SimTK::Body::Rigid body(ToMassProperties(chain.bodies()[i]));
      const SimTK::Transform X_PF = ToTransform(j.X_PJ * X_JA);
      const SimTK::Transform X_BM = ToTransform(X_JA);
      if (j.type == JointType::kRevolute) {
        arm_.push_back(SimTK::MobilizedBody::Pin(parent, X_PF, body, X_BM));
      } else {
        arm_.push_back(SimTK::MobilizedBody::Slider(parent, X_PF, body, X_BM));
      }
      parent = arm_.back();
    }
    // joint stops and damping, scaled to the inertia each joint sees at q
    const Eigen::VectorXd inertia = chain.CalcMassMatrixDiagonal(q);
    std::vector<StopForce::Stop> stops;
    const double w_servo = 2.0 * SimTK::Pi * config_.servo_bandwidth_hz;
    linear_.assign(n_, JointLinearModel{});
    for (int i = 0; i < n_; ++i) {
      const ChainJoint& j = chain.joint(i);
      // ExponentialEuler's linear part per joint, in accelerations: the servo's feedback (exact
      // for computed_torque, and for pd_gravity at M_ii(q)), the joint damping, an engaged stop
      JointLinearModel& m = linear_[i];
      m.inertia = inertia[i];
      if (config_.servo) {
        m.P = w_servo * w_servo;
        m.D = 2.0 * config_.servo_damping_ratio * w_servo;
        // pd_gravity's gains are torques: coupled through the inertia like any joint force
        if (config_.servo_type != "computed_torque") {
          m.K = inertia[i] * m.P;
          m.C = inertia[i] * m.D;
        }
      }
      if (config_.joint_stops && std::isfinite(j.lower) && std::isfinite(j.upper)) {
        const double w = 2.0 * SimTK::Pi * config_.stop_frequency_hz;
        stops.push_back({arm_[i], j.lower, j.upper, inertia[i] * w * w,
                         2.0 * config_.stop_damping_ratio * inertia[i] * w});
        m.has_stops = true;
        m.lower = j.lower;
        m.upper = j.upper;
        m.P_stop = w * w;
        m.D_stop = 2.0 * config_.stop_damping_ratio * w;
      }
      if (config_.joint_damping && j.damping > 0.0) {
        SimTK::Force::MobilityLinearDamper(*forces_, arm_[i], SimTK::MobilizerUIndex(0), j.damping);
        m.D += j.damping / inertia[i];
        m.C += j.damping;
      }
    }
    if (!stops.empty()) SimTK::Force::Custom(*forces_, new StopForce(std::move(stops)));
    // the servo
    const double w = 2.0 * SimTK::Pi * config_.servo_bandwidth_hz;
    const bool computed_torque = config_.servo_type == "computed_torque";
    const Eigen::VectorXd scale = computed_torque ? Eigen::VectorXd::Ones(n_) : inertia;
    kp_ = scale * w * w;
    kd_ = scale * 2.0 * config_.servo_damping_ratio * w;
    Eigen::VectorXd effort = Eigen::VectorXd::Zero(n_);
    if (config_.effort_limits) {
      for (int i = 0; i < n_; ++i) effort[i] = chain.joint(i).effort_limit;
    }
    auto* servo = new ServoForce(*forces_, *matter_, arm_, &model_.chain, kp_, kd_,
                                 Eigen::Vector3d(0, 0, -config_.gravity), config_.servo,
                                 computed_torque, effort);
    servo_ = servo;
    SimTK::Force::Custom(*forces_, servo);  // the force subsystem owns it
    // the gripped object, if any, is a body welded to the last link (a Weld mobilizer: no degrees
    // of freedom and no constraint); resting objects are not in the multibody system at all
    // (contact is not simulated, so they only need their pose)
    if (gripped_) {
      const ObjectRecord& rec = objects_[*gripped_];
      const SimTK::Body::Rigid body(ToMassProperties(ObjectInertial(rec.spec)));
      payload_body_ = std::make_unique<SimTK::MobilizedBody::Weld>(
          arm_.back(), ToTransform(chain.X_LT() * rec.X_TO), body, SimTK::Transform());
      servo->set_payload(TransformInertial(ObjectInertial(rec.spec), rec.X_TO));
    }
    SimTK::State state = system_->realizeTopology();
    system_->realizeModel(state);
    state.setTime(t);
    for (int i = 0; i < n_; ++i) {
      arm_[i].setOneQ(state, SimTK::MobilizerQIndex(0), q[i]);
      arm_[i].setOneU(state, SimTK::MobilizerUIndex(0), u[i]);
    }
    WriteSetpoint(&state, t, q_sp_, qd_sp_);
    q_index_.resize(n_);
    u_index_.resize(n_);
    for (int i = 0; i < n_; ++i) {
      q_index_[i] = arm_[i].getFirstQIndex(state);
      u_index_[i] = arm_[i].getFirstUIndex(state);
    }
    if (exponential()) {
      own_state_ = state;
    } else {
      integ_ = MakeIntegrator();
      integ_->initialize(state);
    }
  }

  bool exponential() const { return config_.integrator == "ExponentialEuler"; }

  std::unique_ptr<SimTK::Integrator> MakeIntegrator() const {
    std::unique_ptr<SimTK::Integrator> integ;
    const std::string& name = config_.integrator;
    if (name == "RungeKuttaMerson")
      integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(*system_);
    else if (name == "RungeKutta3")
      integ = std::make_unique<SimTK::RungeKutta3Integrator>(*system_);
    else if (name == "RungeKuttaFeldberg")
      integ = std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(*system_);
    else if (name == "SemiExplicitEuler") {
      integ = std::make_unique<SimTK::SemiExplicitEulerIntegrator>(*system_, config_.fixed_step);
    } else if (name == "SemiExplicitEuler2")
      integ = std::make_unique<SimTK::SemiExplicitEuler2Integrator>(*system_);
    else if (name == "Verlet")
      integ = std::make_unique<SimTK::VerletIntegrator>(*system_);
    RPD_DEMAND(integ != nullptr, "unknown integrator survived validation");
    integ->setAccuracy(config_.accuracy);
    if (config_.fixed_step > 0.0) integ->setFixedStepSize(config_.fixed_step);
    integ->setReturnEveryInternalStep(true);  // Integrate checks for NaN after every step
    return integ;
  }

  void WriteSetpoint(SimTK::State* state, double t0, const Eigen::VectorXd& q_sp,
                     const Eigen::VectorXd& qd_sp) const {
    SimTK::Vector& sp = SimTK::Value<SimTK::Vector>::updDowncast(
                            forces_->updDiscreteVariable(*state, servo_->index()))
                            .upd();
    sp[0] = t0;
    for (int i = 0; i < n_; ++i) {
      sp[1 + i] = q_sp[i];
      sp[1 + n_ + i] = qd_sp[i];
    }
  }

  // ----- state access -------------------------------------------------------------------------

  const SimTK::State& state() const { return integ_ ? integ_->getState() : own_state_; }
  double Now() const { return state().getTime(); }
  // the state to change between steps (the set-point); Restart() then tells the integrator
  SimTK::State& AdvancedState() { return integ_ ? integ_->updAdvancedState() : own_state_; }
  void Restart() {
    if (integ_) integ_->reinitialize(SimTK::Stage::Dynamics, false);
  }
  void Initialize(const SimTK::State& s) {
    if (integ_) {
      integ_->initialize(s);
    } else {
      own_state_ = s;
    }
  }

  Eigen::VectorXd Q() const {
    Eigen::VectorXd q(n_);
    const SimTK::Vector& all = state().getQ();
    for (int i = 0; i < n_; ++i) q[i] = all[q_index_[i]];
    return q;
  }
  Eigen::VectorXd U() const {
    Eigen::VectorXd u(n_);
    const SimTK::Vector& all = state().getU();
    for (int i = 0; i < n_; ++i) u[i] = all[u_index_[i]];
    return u;
  }

  Eigen::Isometry3d ObjectPoseNow(size_t k) const {
    if (gripped_ && *gripped_ == k) return model_.chain.CalcToolPose(Q()) * objects_[k].X_TO;
    return objects_[k].X_WO;
  }

  // ----- stepping -----------------------------------------------------------------------------

  // integrates to t_end; false (and failed_) on NaN or integrator failure. The integrator returns
  // after every internal step (setReturnEveryInternalStep), so q and u are checked after each.
  bool Integrate(double t_end) {
    if (failed_) return false;
    if (!integ_) return IntegrateExponential(t_end);
    // the step budget of this interval: a bounded number of steps, so a step size that collapses
    // (a stiff stop under error control) ends as kStalled instead of running on for ever
    const double t_begin = integ_->getTime();
    const double allowed =
        std::max<double>(SimulationConfig::kMinStepsPerInterval,
                         std::ceil((t_end - t_begin) * config_.max_steps_per_second));
    long long returns = 0, taken_here = 0;
    try {
      while (integ_->getTime() < t_end - 1e-12) {
        if (static_cast<double>(returns) >= allowed) {
          return Fail(
              fmt::format("the integrator took {} steps in a {:.4g} s set-point interval and got "
                          "only to t = {:.6f} s of t = {:.6f} s (last step {:.3g} s; budget {:g} "
                          "steps per simulated second, max_steps_per_second)",
                          taken_here, t_end - t_begin, integ_->getTime(), t_end,
                          integ_->getPreviousStepSizeTaken(), config_.max_steps_per_second),
              MotionStatus::kStalled);
        }
        const int taken = integ_->getNumStepsTaken();
        const auto status = integ_->stepTo(t_end, t_end);
        const int delta = std::max(0, integ_->getNumStepsTaken() - taken);
        steps_ += delta;
        taken_here += delta;
        ++returns;  // one step per return (setReturnEveryInternalStep)
        if (status == SimTK::Integrator::EndOfSimulation || integ_->isSimulationOver()) {
          return Fail(fmt::format(
              "integrator stopped at t = {:.6f} s: {}", integ_->getTime(),
              SimTK::Integrator::getTerminationReasonString(integ_->getTerminationReason())));
        }
        const SimTK::State& s = integ_->getState();
        for (int i = 0; i < s.getNQ(); ++i) {
          if (!std::isfinite(s.getQ()[i])) {
            return Fail(fmt::format("NaN in the positions at t = {:.6f} s", integ_->getTime()));
          }
        }
        for (int i = 0; i < s.getNU(); ++i) {
          if (!std::isfinite(s.getU()[i])) {
            return Fail(fmt::format("NaN in the velocities at t = {:.6f} s", integ_->getTime()));
          }
        }
      }
    } catch (const std::exception& e) {
      return Fail(fmt::format("Simbody failed at t = {:.6f} s: {}", integ_->getTime(), e.what()));
    }
    return true;
  }

  // ExponentialEuler (README): fixed steps (the set-point interval, or fixed_step at most), each
  // one evaluation of the accelerations by Simbody; per joint the linear part (servo feedback,
  // damping, an engaged stop; linear_) is solved exactly over the step, the ramp of the
  // set-point included, and the rest of the acceleration (Coriolis, effort clamping, the stops'
  // one-sidedness, inertia coupling) is held at its value at the step's start
  bool IntegrateExponential(double t_end) {
    const double t_begin = own_state_.getTime();
    const double span = t_end - t_begin;
    if (!(span > 1e-12)) return true;
    const int steps =
        config_.fixed_step > 0.0
            ? std::max(1, static_cast<int>(std::ceil(span / config_.fixed_step - 1e-9)))
            : 1;
    const double h_nominal = span / steps;
    const double allowed = std::max<double>(SimulationConfig::kMinStepsPerInterval,
                                            std::ceil(span * config_.max_steps_per_second));
    long long taken = 0;
    try {
      while (own_state_.getTime() < t_end - 1e-12) {
        if (static_cast<double>(taken) >= allowed) {
          return Fail(fmt::format("the integrator took {} steps in a {:.4g} s set-point interval "
                                  "and got only to t = {:.6f} s of t = {:.6f} s (budget {:g} "
                                  "steps per simulated second, max_steps_per_second)",
                                  taken, span, Now(), t_end, config_.max_steps_per_second),
                      MotionStatus::kStalled);
        }
        if (!ExponentialStep(h_nominal, t_end - own_state_.getTime())) return false;
        ++taken;
      }
    } catch (const std::exception& e) {
      return Fail(fmt::format("Simbody failed at t = {:.6f} s: {}", Now(), e.what()));
    }
    return true;
  }

  // One step of at most h_max toward the end of the interval, `left` seconds away. The step is
  // cut where the part of the joint forces that it holds constant (the inertia coupling of the
  // damping, the stops and a pd_gravity servo: M^-1 C and M^-1 K less their diagonal model) would
  // make it unstable: h <= 1 / |M^-1 C - C / M0|, h <= 1 / sqrt(|M^-1 K - K / M0|) (row norms).
  bool ExponentialStep(double h_max, double left) {
    SimTK::State& s = own_state_;
    system_->realize(s, SimTK::Stage::Acceleration);
    const SimTK::Vector& udot = s.getUDot();
    const SimTK::Vector& q = s.getQ();
    const SimTK::Vector& u = s.getU();
    const SimTK::Vector& sp =
        SimTK::Value<SimTK::Vector>::downcast(forces_->getDiscreteVariable(s, servo_->index()))
            .get();
    const double t = s.getTime();
    // which joints are on a stop, and the stable step of what is held constant
    engaged_.resize(n_);
    stiffness_.resize(n_);
    damping_.resize(n_);
    bool coupled = false;
    for (int i = 0; i < n_; ++i) {
      const JointLinearModel& m = linear_[i];
      engaged_[i] = m.Engaged(q[q_index_[i]], u[u_index_[i]]);
      stiffness_[i] = m.K + (engaged_[i] ? m.inertia * m.P_stop : 0.0);
      damping_[i] = m.C + (engaged_[i] ? m.inertia * m.D_stop : 0.0);
      coupled = coupled || stiffness_[i] > 0.0 || damping_[i] > 0.0;
    }
    double h = std::min(h_max, left);
    // the coupling changes with the configuration: recomputed when a joint moved by more than
    // kGuardRefresh or a stop engaged or let go
    bool refresh = !guard_valid_ || engaged_ != guard_engaged_;
    for (int i = 0; i < n_ && !refresh; ++i) {
      refresh = std::abs(q[q_index_[i]] - guard_q_[i]) > kGuardRefresh;
    }
    if (coupled && refresh) {
      guard_valid_ = true;
      guard_engaged_ = engaged_;
      guard_q_.resize(n_);
      for (int i = 0; i < n_; ++i) guard_q_[i] = q[q_index_[i]];
      matter_->calcMInv(s, minv_);
      double rho_c = 0.0, rho_k = 0.0;
      for (int i = 0; i < n_; ++i) {
        double row_c = 0.0, row_k = 0.0;
        for (int j = 0; j < n_; ++j) {
          const double mij = minv_(u_index_[i], u_index_[j]);
          const double model = i == j ? 1.0 / linear_[j].inertia : 0.0;
          row_c += std::abs((mij - model) * damping_[j]);
          row_k += std::abs((mij - model) * stiffness_[j]);
        }
        rho_c = std::max(rho_c, row_c);
        rho_k = std::max(rho_k, row_k);
      }
      h_stable_ = std::numeric_limits<double>::infinity();
      if (rho_c > 0.0) h_stable_ = std::min(h_stable_, 1.0 / rho_c);
      if (rho_k > 0.0) h_stable_ = std::min(h_stable_, 1.0 / std::sqrt(rho_k));
    }
    if (!coupled) h_stable_ = std::numeric_limits<double>::infinity();
    // velocity-dependent forces (Coriolis, centrifugal) are held constant too: no joint turns
    // more than kMaxStepRotation in one step
    double h_limit = h_stable_;
    for (int i = 0; i < n_; ++i) {
      const double speed = std::abs(u[u_index_[i]]);
      if (speed > 0.0) h_limit = std::min(h_limit, kMaxStepRotation / speed);
    }
    // equal pieces of what is left, none longer than the stable step
    if (h > h_limit) h = left / std::ceil(left / h_limit);
    if (left - h < 1e-3 * h_max) h = left;  // no sliver of a step at the end
    const double since = t - sp[0];
    next_q_.resize(n_);
    next_u_.resize(n_);
    const auto propagate = [&](double step) {
      for (int i = 0; i < n_; ++i) {
        JointLinearModel& m = linear_[i];
        const double qi = q[q_index_[i]], ui = u[u_index_[i]];
        Propagator& prop = engaged_[i] ? m.engaged : m.free;
        const double P = m.P + (engaged_[i] ? m.P_stop : 0.0);
        const double D = m.D + (engaged_[i] ? m.D_stop : 0.0);
        prop.Update(P, D, step);
        // the error from the set-point ramp, and the acceleration the linear part leaves out
        const double v_ref = sp[1 + n_ + i];
        const double q_ref = sp[1 + i] + v_ref * since;
        const double x = qi - q_ref, v = ui - v_ref;
        const double f = udot[u_index_[i]] + P * x + D * v;
        const Eigen::Vector2d z1 = prop.E * Eigen::Vector3d(x, v, f);
        next_q_[i] = q_ref + v_ref * step + z1[0];
        next_u_[i] = v_ref + z1[1];
      }
    };
    propagate(h);
    // a joint that reaches or leaves its stop during the step: the step ends there (linear
    // interpolation of the crossing), so that the stop's force (and its damper's jump) starts
    // and ends where the joint crosses the limit, not a step later
    double fraction = 1.0;
    for (int i = 0; i < n_; ++i) {
      const JointLinearModel& m = linear_[i];
      if (!m.has_stops) continue;
      const double q0 = q[q_index_[i]], u0 = u[u_index_[i]];
      const double q1 = next_q_[i], u1 = next_u_[i];
      if (m.Engaged(q1, u1) == static_cast<bool>(engaged_[i])) continue;
      // where one of the two conditions of Engaged changes sign
      for (const double limit : {m.upper, m.lower}) {
        const double x0 = q0 - limit, x1 = q1 - limit;
        const double g0 = m.P_stop * x0 + m.D_stop * u0, g1 = m.P_stop * x1 + m.D_stop * u1;
        if ((x0 > 0.0) != (x1 > 0.0)) fraction = std::min(fraction, x0 / (x0 - x1));
        if ((g0 > 0.0) != (g1 > 0.0)) fraction = std::min(fraction, g0 / (g0 - g1));
      }
    }
    fraction = std::clamp(fraction, 0.0, 1.0);
    if (fraction < 1.0) {
      const double shorter = std::max(1e-3 * h_max, fraction * h * (1.0 + 1e-6));
      if (shorter < h) {
        h = shorter;
        propagate(h);
      }
    }
    for (int i = 0; i < n_; ++i) {
      if (!std::isfinite(next_q_[i])) {
        return Fail(fmt::format("NaN in the positions at t = {:.6f} s", t + h));
      }
      if (!std::isfinite(next_u_[i])) {
        return Fail(fmt::format("NaN in the velocities at t = {:.6f} s", t + h));
      }
    }
    SimTK::Vector& q_out = s.updQ();
    for (int i = 0; i < n_; ++i) q_out[q_index_[i]] = next_q_[i];
    SimTK::Vector& u_out = s.updU();
    for (int i = 0; i < n_; ++i) u_out[u_index_[i]] = next_u_[i];
    s.setTime(t + h);
    ++steps_;
    return true;
  }

  bool Fail(const std::string& why, MotionStatus status = MotionStatus::kSimulationFailed) {
    failed_ = true;
    failure_ = why;
    failure_status_ = status;
    return false;
  }

  double tick() const { return 1.0 / config_.setpoint_rate_hz; }

  // one set-point interval: hold (q_sp_ -> q_next linearly) for dt, update the jaws
  bool Tick(const Eigen::VectorXd& q_next, double dt) {
    if (failed_) return false;
    const double t0 = Now();
    // the budgets: the robot's simulated time in all, and the running move's
    if (t0 + dt > config_.time_budget + 1e-9) {
      return Fail(fmt::format("the simulated-time budget of {:g} s (time_budget) is used up at "
                              "t = {:.3f} s",
                              config_.time_budget, t0),
                  MotionStatus::kBudgetExceeded);
    }
    if (t0 + dt > move_deadline_ + 1e-9) {
      return Fail(fmt::format("{} ran past its budget of {:.3g} s at t = {:.3f} s", move_name_,
                              move_budget_, t0),
                  MotionStatus::kBudgetExceeded);
    }
    qd_sp_ = (q_next - q_sp_) / dt;
    WriteSetpoint(&AdvancedState(), t0, q_sp_, qd_sp_);
    Restart();
    const bool ok = Integrate(t0 + dt);
    q_sp_ = q_next;
    UpdateGripper(dt);
    if (ok && observer_) observer_(Now(), q_sp_);
    return ok;
  }

  // holds the set-point for `duration` (whole ticks)
  bool Hold(double duration) {
    const int ticks = std::max(1, static_cast<int>(std::ceil(duration / tick() - 1e-9)));
    const double dt = duration / ticks;
    for (int k = 0; k < ticks; ++k) {
      if (!Tick(q_sp_, dt)) return false;
    }
    return true;
  }

  // ----- gripper ------------------------------------------------------------------------------

  struct BetweenJaws {
    size_t object;           // index into objects_
    double width;            // its width along the closing axis, m
    double offset;           // its centre's offset from the tool origin along that axis, m
    Eigen::Vector3d axis_W;  // the closing axis (unit) in the world
  };

  // the object between the jaws (nearest the tool origin)
  std::optional<BetweenJaws> ObjectBetweenJaws() const {
    if (!model_.gripper) return std::nullopt;
    const GripperParams& g = *model_.gripper;
    const Eigen::Isometry3d X_WT = model_.chain.CalcToolPose(Q());
    const Eigen::Vector3d c_T = g.closing_axis_T;
    const Eigen::Vector3d z_T = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d e_T = z_T.cross(c_T).normalized();
    std::optional<BetweenJaws> best;
    double best_distance = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < objects_.size(); ++k) {
      const Eigen::Isometry3d X_TO = X_WT.inverse() * ObjectPoseNow(k);
      const Eigen::Matrix3d R_OT = X_TO.linear().transpose();
      const Eigen::Vector3d p = X_TO.translation();
      const ObjectSpec& spec = objects_[k].spec;
      const double half_c = HalfExtentAlong(spec, R_OT * c_T);
      const double half_z = HalfExtentAlong(spec, R_OT * z_T);
      const double half_e = HalfExtentAlong(spec, R_OT * e_T);
      const bool inside = std::abs(p.dot(c_T)) + half_c <= 0.5 * width_ + 1e-6 &&
                          std::abs(p.dot(z_T)) <= 0.5 * g.finger_length + half_z &&
                          std::abs(p.dot(e_T)) <= 0.5 * g.finger_depth + half_e;
      if (inside && p.norm() < best_distance) {
        best_distance = p.norm();
        const Eigen::Vector3d u_T = c_T.normalized();
        best = BetweenJaws{k, 2.0 * half_c, p.dot(u_T), X_WT.linear() * u_T};
      }
    }
    return best;
  }

  void UpdateGripper(double dt) {
    if (!model_.gripper) return;
    const GripperParams& g = *model_.gripper;
    const double step = g.speed * dt;
    if (!closing_) {
      width_ = std::min(g.max_width, width_ + step);
      return;
    }
    if (gripped_) return;  // jaws rest on the gripped object
    const auto between = ObjectBetweenJaws();
    const double stop = between ? std::max(g.min_width, between->width) : g.min_width;
    width_ = std::max(stop, width_ - step);
    if (!between) return;
    // self-centring: the nearer jaw pushes the part along the closing axis (it slides on its
    // support; contact is not simulated, so the push is kinematic), so a part that was between the
    // jaws ends centred and gripped whatever its offset
    const size_t k = between->object;
    const double offset = between->offset;
    const double allowed = std::max(0.0, 0.5 * width_ - 0.5 * between->width);
    if (std::abs(offset) > allowed) {
      const double target = offset > 0.0 ? allowed : -allowed;
      objects_[k].X_WO.translation() += (target - offset) * between->axis_W;
    }
    if (width_ <= stop + 1e-12) Attach(k);
  }

  // rebuilds the system at the current state (called at a set-point boundary)
  void Rebuild() {
    const Eigen::VectorXd q = Q(), u = U();
    Build(q, u, Now());
  }

  // weld object k to the tool where it is now: the system is rebuilt with the object as a body
  // welded to the last link, and the servo's gravity compensation takes it as payload
  void Attach(size_t k) {
    objects_[k].X_TO = model_.chain.CalcToolPose(Q()).inverse() * objects_[k].X_WO;
    gripped_ = k;
    Rebuild();
  }

  // why `name` cannot name a new `kind` ("object" or "support"; objects and supports share one
  // name space): "object 'x' exists already", "'x' is the name of a support"; empty when free
  std::string NameClash(const std::string& name, const std::string& kind) const {
    std::string taken;
    for (const ObjectRecord& rec : objects_) {
      if (rec.spec.name == name) taken = "object";
    }
    for (const SupportRecord& s : supports_) {
      if (s.name == name) taken = "support";
    }
    if (taken.empty()) return {};
    if (taken == kind) return fmt::format("{} '{}' exists already", kind, name);
    return fmt::format("'{}' is the name of {} {}", name, taken == "object" ? "an" : "a", taken);
  }

  // the gripped object leaves the multibody system and drops onto what is below it (Release)
  void Detach() {
    if (!gripped_) return;
    const size_t k = *gripped_;
    objects_[k].X_WO = ObjectPoseNow(k);
    gripped_.reset();
    Rebuild();
    last_release_ = Release(k);
  }

  // object k, released at rest at objects_[k].X_WO, drops vertically onto the highest top surface
  // under its footprint (supports and the other resting objects) whose top is at most
  // kReleaseTolerance above its bottom; with nothing below it stays
  ReleaseInfo Release(size_t k) {
    ObjectRecord& rec = objects_[k];
    const Eigen::Matrix3d R_OW = rec.X_WO.linear().transpose();
    const auto half = [](const ObjectSpec& spec, const Eigen::Matrix3d& R_OW_, int axis) {
      return HalfExtentAlong(spec, R_OW_ * Eigen::Vector3d::Unit(axis));
    };
    const Eigen::Vector3d p = rec.X_WO.translation();
    const double bottom = p.z() - half(rec.spec, R_OW, 2);
    const Eigen::Vector2d h(half(rec.spec, R_OW, 0), half(rec.spec, R_OW, 1));
    const Eigen::Matrix2d I2 = Eigen::Matrix2d::Identity();
    ReleaseInfo info;
    info.object = rec.spec.name;
    double best_top = -std::numeric_limits<double>::infinity();
    const auto consider = [&](const std::string& name, double top, const Eigen::Vector2d& c,
                              const Eigen::Matrix2d& axes, const Eigen::Vector2d& h2) {
      if (top > bottom + SimulatedRobot::kReleaseTolerance || top <= best_top) return;
      if (!RectanglesOverlap(p.head<2>(), I2, h, c, axes, h2)) return;
      best_top = top;
      info.support = name;
    };
    for (const SupportRecord& s : supports_) {
      const Eigen::Matrix2d axes = s.X_WS.linear().topLeftCorner<2, 2>();
      consider(s.name, s.X_WS.translation().z() + 0.5 * s.size.z(), s.X_WS.translation().head<2>(),
               axes, 0.5 * s.size.head<2>());
    }
    for (size_t j = 0; j < objects_.size(); ++j) {
      if (j == k) continue;
      const ObjectRecord& o = objects_[j];
      const Eigen::Matrix3d R = o.X_WO.linear().transpose();
      consider(o.spec.name, o.X_WO.translation().z() + half(o.spec, R, 2),
               o.X_WO.translation().head<2>(), I2,
               Eigen::Vector2d(half(o.spec, R, 0), half(o.spec, R, 1)));
    }
    if (!info.support.empty()) {
      info.drop = bottom - best_top;
      rec.X_WO.translation().z() -= info.drop;
    }
    return info;
  }

  // ----- motions ------------------------------------------------------------------------------

  MotionResult Settle(const Eigen::Isometry3d& X_target, double t_start, bool check_rotation) {
    MotionResult r;
    const double t_end = Now() + config_.settle_time;
    while (true) {
      const Eigen::Isometry3d X = model_.chain.CalcToolPose(Q());
      r.position_error = (X.translation() - X_target.translation()).norm();
      r.rotation_error = check_rotation ? PoseRotationError(X, X_target).norm() : 0.0;
      if (r.position_error <= config_.settle_tolerance) break;
      if (Now() >= t_end - 1e-12) {
        r.status = MotionStatus::kNotSettled;
        r.reason = fmt::format("tool {:.3g} m from the target after settling {:.3g} s",
                               r.position_error, config_.settle_time);
        break;
      }
      if (!Tick(q_sp_, tick())) break;
    }
    if (failed_) {
      r.status = failure_status_;
      r.reason = failure_;
    }
    r.duration = Now() - t_start;
    X_cmd_ = model_.chain.CalcToolPose(q_sp_);
    return r;
  }

  MotionResult FailedResult() const {
    MotionResult r;
    r.status = failure_status_;
    r.reason = failure_;
    return r;
  }

  // the simulated-time budget of a move whose profile takes `duration` at the motion limits
  double MoveBudget(double duration) const {
    return config_.move_time_factor * duration + config_.move_time_margin + config_.settle_time;
  }
  // a move starts: Tick stops it (kBudgetExceeded) if it runs past `budget`
  void BeginMove(const char* name, double budget) {
    move_name_ = name;
    move_budget_ = budget;
    move_deadline_ = Now() + budget;
  }
  MotionResult EndMove(MotionResult r) {
    move_deadline_ = std::numeric_limits<double>::infinity();
    return r;
  }

  MotionResult MoveJoints(const Eigen::VectorXd& q_target, const MotionLimits& limits) {
    if (failed_) return FailedResult();
    if (q_target.size() != n_) {
      throw DataError(
          fmt::format("MoveJoints: target of size {} for a {}-joint chain", q_target.size(), n_));
    }
    MotionResult r;
    const KinematicChain& chain = model_.chain;
    if (!chain.WithinLimits(q_target, 1e-12)) {
      r.status = MotionStatus::kUnreachable;
      for (int i = 0; i < n_; ++i) {
        const ChainJoint& j = chain.joint(i);
        if (q_target[i] < j.lower || q_target[i] > j.upper) {
          r.reason = fmt::format("joint '{}': target {:.6g} outside [{:.6g}, {:.6g}]", j.name,
                                 q_target[i], j.lower, j.upper);
          break;
        }
      }
      return r;
    }
    const double t_start = Now();
    const Eigen::VectorXd q0 = q_sp_;
    const Eigen::VectorXd d = q_target - q0;
    double v_s = std::numeric_limits<double>::infinity(), a_s = v_s;
    for (int i = 0; i < n_; ++i) {
      if (std::abs(d[i]) < 1e-15) continue;
      const double v_lim =
          chain.joint(i).velocity_limit > 0.0 ? chain.joint(i).velocity_limit : 1.0;
      v_s = std::min(v_s, limits.joint_speed_fraction * v_lim / std::abs(d[i]));
      a_s = std::min(a_s, limits.joint_acceleration / std::abs(d[i]));
    }
    const TrapezoidProfile p =
        std::isfinite(v_s) ? TrapezoidProfile::Make(v_s, a_s) : TrapezoidProfile{};
    if (t_start + p.duration > config_.time_budget) {
      r.status = MotionStatus::kBudgetExceeded;
      r.reason = fmt::format(
          "the joint move would take {:.3g} s from t = {:.3f} s, beyond the simulated-time "
          "budget of {:g} s (time_budget)",
          p.duration, t_start, config_.time_budget);
      return r;
    }
    BeginMove("MOVE", MoveBudget(p.duration));
    if (p.duration > 0.0) {
      const int ticks = std::max(1, static_cast<int>(std::ceil(p.duration / tick() - 1e-9)));
      const double dt = p.duration / ticks;
      for (int k = 1; k <= ticks; ++k) {
        if (!Tick(q0 + d * p.Position(k * dt), dt)) return EndMove(FailedResult());
      }
    }
    return EndMove(Settle(chain.CalcToolPose(q_target), t_start, true));
  }

  MotionResult MoveLinear(const Eigen::Isometry3d& X_target, const MotionLimits& limits) {
    if (failed_) return FailedResult();
    MotionResult r;
    const KinematicChain& chain = model_.chain;
    const bool full_pose = n_ >= 6;
    const Eigen::Isometry3d X0 = chain.CalcToolPose(q_sp_);
    const Eigen::Vector3d dp = X_target.translation() - X0.translation();
    const Eigen::Quaterniond r0(X0.linear()), r1(X_target.linear());
    const double angle = full_pose ? r0.angularDistance(r1) : 0.0;
    double v_s = std::numeric_limits<double>::infinity(), a_s = v_s;
    if (dp.norm() > 1e-12) {
      v_s = limits.linear_speed / dp.norm();
      a_s = limits.linear_acceleration / dp.norm();
    }
    if (angle > 1e-12) {
      v_s = std::min(v_s, limits.angular_speed / angle);
      a_s = std::min(a_s, limits.angular_acceleration / angle);
    }
    const double t_start = Now();
    IkOptions ik;
    ik.task = full_pose ? IkTask::kPose : IkTask::kPosition;
    if (!std::isfinite(v_s)) {
      const IkResult sol = SolveIk(model_, X_target, q_sp_, ik);
      if (!sol.ok()) {
        r.status = MotionStatus::kUnreachable;
        r.reason = sol.reason;
        return r;
      }
      BeginMove("MOVES", MoveBudget(0.0));
      return EndMove(Settle(X_target, t_start, full_pose));
    }
    // plan the whole joint path first (nothing moves if any point is unreachable or the joint
    // path jumps); slow down, at most max_slowdowns times, until the joint velocity limits hold,
    // and never beyond the move's budget
    const auto pose_at = [&](double s) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = X0.translation() + s * dp;
      X.linear() = r0.slerp(s, r1).toRotationMatrix();
      return X;
    };
    const auto v_limit = [&](int i) {
      return chain.joint(i).velocity_limit > 0.0 ? chain.joint(i).velocity_limit : 1.0;
    };
    const double nominal = TrapezoidProfile::Make(v_s, a_s).duration;
    const double budget = MoveBudget(nominal);
    Eigen::MatrixXd path;  // n x ticks: the set-points
    double dt = 0.0;
    for (int attempt = 0;; ++attempt) {
      const TrapezoidProfile p = TrapezoidProfile::Make(v_s, a_s);
      if (p.duration + config_.settle_time > budget * (1.0 + 1e-9)) {
        r.status = MotionStatus::kBudgetExceeded;
        r.reason = fmt::format(
            "the straight line exceeds the joint velocity limits: slowed down to them it would "
            "take {:.3g} s, beyond the move's budget of {:.3g} s ({:g} x {:.3g} s at the motion "
            "limits + {:g} s + settling {:g} s)",
            p.duration, budget, config_.move_time_factor, nominal, config_.move_time_margin,
            config_.settle_time);
        return r;
      }
      if (t_start + p.duration > config_.time_budget) {
        r.status = MotionStatus::kBudgetExceeded;
        r.reason = fmt::format(
            "the straight line would take {:.3g} s from t = {:.3f} s, beyond the simulated-time "
            "budget of {:g} s (time_budget)",
            p.duration, t_start, config_.time_budget);
        return r;
      }
      const int ticks = std::max(1, static_cast<int>(std::ceil(p.duration / tick() - 1e-9)));
      dt = p.duration / ticks;
      path.resize(n_, ticks);
      Eigen::VectorXd seed = q_sp_;
      double ratio = 0.0, worst_s0 = 0.0, worst_s1 = 0.0;
      int worst = -1;
      for (int k = 1; k <= ticks; ++k) {
        const double s = p.Position(k * dt);
        const IkResult sol = SolveIk(model_, pose_at(s), seed, ik);
        if (!sol.ok()) {
          r.status = MotionStatus::kUnreachable;
          r.reason = fmt::format("the straight line is not feasible at {:.0f}% of its length: {}",
                                 100.0 * s, sol.reason);
          return r;
        }
        for (int i = 0; i < n_; ++i) {
          const double ri = std::abs(sol.q[i] - seed[i]) / dt / v_limit(i);
          if (ri > ratio) {
            ratio = ri;
            worst = k - 1;
            worst_s0 = p.Position((k - 1) * dt);
            worst_s1 = s;
          }
        }
        path.col(k - 1) = sol.q;
        seed = sol.q;
      }
      if (ratio <= 1.0) break;
      // a jump of the joint path (another IK branch) is no speed problem: slowing down cannot
      // remove it, the arm would have to change its configuration on the way
      Eigen::VectorXd q_before = q_sp_;
      if (worst > 0) q_before = path.col(worst - 1);
      if (const std::string jump =
              PathJump(pose_at, worst_s0, worst_s1, q_before, path.col(worst), ik);
          !jump.empty()) {
        r.status = MotionStatus::kUnreachable;
        r.reason = jump;
        return r;
      }
      if (attempt >= config_.max_slowdowns) {
        r.status = MotionStatus::kUnreachable;
        r.reason = fmt::format(
            "the straight line needs {:.3g} times the joint velocity limits (near a singularity) "
            "after {} slow-downs",
            ratio, attempt);
        return r;
      }
      v_s /= 1.2 * ratio;
      a_s /= 1.44 * ratio * ratio;
    }
    BeginMove("MOVES", budget);
    for (int k = 0; k < path.cols(); ++k) {
      if (!Tick(path.col(k), dt)) return EndMove(FailedResult());
    }
    return EndMove(Settle(X_target, t_start, full_pose));
  }

  // Whether the joint path of a straight line jumps between the line parameters s0 and s1 (the
  // IK solutions q0 and q1 there): the interval is bisected 24 times, following the half whose
  // joints move more, each point solved from the one before. On a continuous path the joint
  // change shrinks with the interval; a change that stays above a quarter of the first is a jump
  // to another arm configuration (a joint at its limit, or a singularity crossed). Returns why,
  // or "" when the path is continuous.
  template <class PoseAt>
  std::string PathJump(const PoseAt& pose_at, double s0, double s1, Eigen::VectorXd q0,
                       Eigen::VectorXd q1, const IkOptions& ik) const {
    const double first = (q1 - q0).cwiseAbs().maxCoeff();
    if (!(first > 0.0)) return {};
    for (int it = 0; it < 24; ++it) {
      const double mid = 0.5 * (s0 + s1);
      const IkResult a = SolveIk(model_, pose_at(mid), q0, ik);
      const IkResult b = a.ok() ? SolveIk(model_, pose_at(s1), a.q, ik) : IkResult{};
      if (!a.ok() || !b.ok()) {
        return fmt::format("the straight line is not feasible at {:.0f}% of its length: {}",
                           100.0 * mid, a.ok() ? b.reason : a.reason);
      }
      if ((a.q - q0).cwiseAbs().maxCoeff() >= (b.q - a.q).cwiseAbs().maxCoeff()) {
        s1 = mid;
        q1 = a.q;
      } else {
        s0 = mid;
        q0 = a.q;
        q1 = b.q;
      }
    }
    const Eigen::VectorXd d = (q1 - q0).cwiseAbs();
    Eigen::Index joint = 0;
    if (d.maxCoeff(&joint) < 0.25 * first) return {};
    const KinematicChain& chain = model_.chain;
    std::string at_limit;
    for (int i = 0; i < n_; ++i) {
      const ChainJoint& j = chain.joint(i);
      const bool upper = q0[i] > j.upper - 1e-3, lower = q0[i] < j.lower + 1e-3;
      if (upper || lower) {
        at_limit += fmt::format("{}joint '{}' at its {} limit {:.4g}", at_limit.empty() ? "" : ", ",
                                j.name, upper ? "upper" : "lower", upper ? j.upper : j.lower);
      }
    }
    return fmt::format(
        "the straight line leaves the arm's configuration at {:.0f}% of its length: joint '{}' "
        "would jump {:.3g} rad there ({}); the rest of the line needs another arm configuration",
        100.0 * s0, chain.joint(static_cast<int>(joint)).name, d[joint],
        at_limit.empty() ? "a singularity" : at_limit);
  }

  TeleopReport StepTeleop(const Eigen::Matrix<double, 6, 1>& V, double period) {
    TeleopReport rep;
    if (failed_) {
      rep.status = failure_status_;
      rep.reason = failure_;
      return rep;
    }
    if (!(period > 0.0))
      throw DataError(fmt::format("StepTeleop: period must be > 0; got {}", period));
    const KinematicChain& chain = model_.chain;
    const bool full_pose = n_ >= 6;
    const int rows = full_pose ? 6 : 3;
    const int ticks = std::max(1, static_cast<int>(std::lround(period / tick())));
    const double dt = period / ticks;
    const double lambda2 = config_.dls_damping * config_.dls_damping;
    for (int k = 0; k < ticks; ++k) {
      // integrate the command over this tick
      X_cmd_.translation() += V.tail<3>() * dt;
      const double w = V.head<3>().norm();
      if (full_pose && w > 0.0) {
        X_cmd_.linear() =
            Eigen::AngleAxisd(w * dt, V.head<3>() / w).toRotationMatrix() * X_cmd_.linear();
      }
      // damped least squares with pose-error feedback, from the set-point
      Eigen::Isometry3d X_sp;
      chain.CalcToolPoseAndJacobian(q_sp_, &X_sp, &J_);
      Eigen::Matrix<double, 6, 1> e;
      e.head<3>() = RotationError(X_cmd_.linear(), X_sp.linear());
      e.tail<3>() = X_cmd_.translation() - X_sp.translation();
      // (at most 6 x 6: on the stack)
      const Eigen::Matrix<double, 6, 1> full_task = V + config_.cartesian_gain * e;
      const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> task = full_task.tail(rows);
      const auto Jt = J_.bottomRows(rows);  // [w; v] rows, or v only
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> A = Jt * Jt.transpose();
      A.diagonal().array() += lambda2;
      Eigen::VectorXd qd = Jt.transpose() * A.ldlt().solve(task);
      // velocity limits: scale the whole vector
      double scale = 1.0;
      for (int i = 0; i < n_; ++i) {
        const double v_lim = chain.joint(i).velocity_limit;
        if (v_lim > 0.0 && std::abs(qd[i]) > v_lim)
          scale = std::min(scale, v_lim / std::abs(qd[i]));
      }
      if (scale < 1.0) rep.limited = true;
      qd *= scale;
      Eigen::VectorXd q_next = q_sp_ + qd * dt;
      const Eigen::VectorXd clamped = chain.Clamp(q_next);
      if ((clamped - q_next).cwiseAbs().maxCoeff() > 0.0) rep.limited = true;
      if (!Tick(clamped, dt)) break;
      if (rep.limited) X_cmd_ = chain.CalcToolPose(q_sp_);  // re-anchor: do not wind up
    }
    if (failed_) {
      rep.status = failure_status_;
      rep.reason = failure_;
      return rep;
    }
    const Eigen::Isometry3d X = chain.CalcToolPose(Q());
    rep.position_error = (X.translation() - X_cmd_.translation()).norm();
    rep.rotation_error = full_pose ? PoseRotationError(X, X_cmd_).norm() : 0.0;
    return rep;
  }

  RobotModel model_;
  SimulationConfig config_;
  Eigen::MatrixXd J_;  // teleoperation's Jacobian (scratch)
  int n_;
  std::unique_ptr<SimTK::MultibodySystem> system_;
  std::unique_ptr<SimTK::SimbodyMatterSubsystem> matter_;
  std::unique_ptr<SimTK::GeneralForceSubsystem> forces_;
  std::vector<SimTK::MobilizedBody> arm_;
  ServoForce* servo_ = nullptr;
  std::vector<ObjectRecord> objects_;
  std::vector<SupportRecord> supports_;
  std::optional<ReleaseInfo> last_release_;
  std::function<void(double, const Eigen::VectorXd&)> observer_;
  std::unique_ptr<SimTK::MobilizedBody::Weld> payload_body_;  // the gripped object, if any
  std::unique_ptr<SimTK::Integrator> integ_;                  // a Simbody integrator, or
  SimTK::State own_state_;                                    // ExponentialEuler's state
  // ExponentialEuler's linear part of each joint (accelerations per m or rad, and per m/s or
  // rad/s) and its propagators
  struct JointLinearModel {
    double P = 0.0, D = 0.0;  // servo feedback and damping, in accelerations
    double inertia = 0.0;     // M_ii at the build, kg m^2 or kg
    double K = 0.0, C = 0.0;  // the part of P, D that are joint forces (N m/rad, N m s/rad)
    bool has_stops = false;
    double lower = 0.0, upper = 0.0, P_stop = 0.0, D_stop = 0.0;  // added beyond a limit
    Propagator free, engaged;
    // is the stop pushing (beyond a limit, and its spring-damper force pointing back: the stop
    // never pulls, StopForce)?
    bool Engaged(double q, double u) const {
      if (!has_stops) return false;
      if (q > upper) return P_stop * (q - upper) + D_stop * u > 0.0;
      if (q < lower) return P_stop * (q - lower) + D_stop * u < 0.0;
      return false;
    }
  };
  std::vector<JointLinearModel> linear_;
  std::vector<int> q_index_, u_index_;  // each joint's entry in the state's q and u
  Eigen::VectorXd next_q_, next_u_, stiffness_, damping_;
  std::vector<char> engaged_;
  SimTK::Matrix minv_;
  // the stable step of ExponentialStep, and where it was computed
  static constexpr double kGuardRefresh = 0.05;     // rad or m
  static constexpr double kMaxStepRotation = 0.05;  // rad or m per step
  bool guard_valid_ = false;
  std::vector<char> guard_engaged_;
  Eigen::VectorXd guard_q_;
  double h_stable_ = std::numeric_limits<double>::infinity();
  Eigen::VectorXd kp_, kd_;
  Eigen::VectorXd q_sp_, qd_sp_;
  Eigen::Isometry3d X_cmd_ = Eigen::Isometry3d::Identity();
  double width_ = 0.0;
  bool closing_ = false;
  std::optional<size_t> gripped_;
  bool failed_ = false;
  std::string failure_;
  MotionStatus failure_status_ = MotionStatus::kOk;
  // the running move's budget (BeginMove / EndMove); infinite between moves
  double move_deadline_ = std::numeric_limits<double>::infinity();
  double move_budget_ = 0.0;
  const char* move_name_ = "the move";
  long long steps_ = 0;
};

// ----- SimulatedRobot -------------------------------------------------------------------------

SimulatedRobot::SimulatedRobot() = default;
SimulatedRobot::~SimulatedRobot() = default;

std::unique_ptr<SimulatedRobot> SimulatedRobot::Create(const RobotModel& model,
                                                       const SimulationConfig& config,
                                                       const Eigen::VectorXd& q0_in) {
  config.Validate();
  const KinematicChain& chain = model.chain;
  const int n = chain.num_joints();
  Eigen::VectorXd q0 = q0_in.size() == 0 ? chain.Clamp(Eigen::VectorXd::Zero(n)) : q0_in;
  if (q0.size() != n) {
    throw DataError(
        fmt::format("SimulatedRobot: q0 of size {} for a {}-joint chain", q0.size(), n));
  }
  if (!chain.WithinLimits(q0)) {
    throw DataError("SimulatedRobot: q0 lies outside the joint limits");
  }
  std::unique_ptr<SimulatedRobot> robot(new SimulatedRobot());
  robot->impl_ = std::make_unique<Impl>(model, config);
  Impl& impl = *robot->impl_;
  impl.q_sp_ = q0;
  impl.qd_sp_ = Eigen::VectorXd::Zero(n);
  impl.width_ = model.gripper ? model.gripper->max_width : 0.0;
  impl.Build(q0, Eigen::VectorXd::Zero(n), 0.0);
  impl.X_cmd_ = chain.CalcToolPose(q0);
  return robot;
}

const RobotModel& SimulatedRobot::model() const { return impl_->model_; }
const SimulationConfig& SimulatedRobot::config() const { return impl_->config_; }
double SimulatedRobot::time() const { return impl_->Now(); }
Eigen::VectorXd SimulatedRobot::q() const { return impl_->Q(); }
Eigen::VectorXd SimulatedRobot::v() const { return impl_->U(); }
Eigen::VectorXd SimulatedRobot::setpoint() const { return impl_->q_sp_; }
Eigen::Isometry3d SimulatedRobot::CommandedToolPose() const { return impl_->X_cmd_; }

Eigen::Isometry3d SimulatedRobot::ToolPose() const {
  return impl_->model_.chain.CalcToolPose(impl_->Q());
}

Eigen::Isometry3d SimulatedRobot::SimbodyToolPose() const {
  const SimTK::State& s = impl_->state();
  impl_->system_->realize(s, SimTK::Stage::Position);
  return FromTransform(impl_->arm_.back().getBodyTransform(s)) * impl_->model_.chain.X_LT();
}

void SimulatedRobot::SetState(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  Impl& m = *impl_;
  if (q.size() != m.n_ || v.size() != m.n_) {
    throw DataError(
        fmt::format("SetState: sizes {} and {} for a {}-joint chain", q.size(), v.size(), m.n_));
  }
  SimTK::State s = m.state();
  for (int i = 0; i < m.n_; ++i) {
    m.arm_[i].setOneQ(s, SimTK::MobilizerQIndex(0), q[i]);
    m.arm_[i].setOneU(s, SimTK::MobilizerUIndex(0), v[i]);
  }
  m.q_sp_ = m.model_.chain.Clamp(q);
  m.qd_sp_.setZero();
  m.WriteSetpoint(&s, s.getTime(), m.q_sp_, m.qd_sp_);
  m.Initialize(s);
  m.X_cmd_ = m.model_.chain.CalcToolPose(q);
}

double SimulatedRobot::KineticEnergy() const {
  const SimTK::State& s = impl_->state();
  impl_->system_->realize(s, SimTK::Stage::Velocity);
  return impl_->system_->calcKineticEnergy(s);
}

double SimulatedRobot::TotalEnergy() const {
  const SimTK::State& s = impl_->state();
  impl_->system_->realize(s, SimTK::Stage::Dynamics);
  return impl_->system_->calcEnergy(s);
}

void SimulatedRobot::AddObject(const ObjectSpec& spec, const Eigen::Isometry3d& X_WO) {
  Impl& m = *impl_;
  if (spec.name.empty()) throw DataError("AddObject: the object needs a name");
  if (const std::string clash = m.NameClash(spec.name, "object"); !clash.empty()) {
    throw DataError("AddObject: " + clash);
  }
  if (!(spec.mass > 0.0) || !(spec.size.minCoeff() > 0.0)) {
    throw DataError(
        fmt::format("AddObject: object '{}' needs a positive mass and sizes", spec.name));
  }
  // resting objects are not simulated bodies (Impl::Build), so adding one needs no rebuild
  ObjectRecord rec;
  rec.spec = spec;
  rec.X_WO = X_WO;
  m.objects_.push_back(rec);
}

void SimulatedRobot::AddObject(const std::string& name, ObjectShape shape,
                               const Eigen::Vector3d& size, double mass,
                               const Eigen::Isometry3d& X_WO) {
  ObjectSpec spec;
  spec.name = name;
  spec.shape = shape;
  spec.size = size;
  spec.mass = mass;
  AddObject(spec, X_WO);
}

std::vector<std::string> SimulatedRobot::ObjectNames() const {
  std::vector<std::string> names;
  for (const ObjectRecord& rec : impl_->objects_) names.push_back(rec.spec.name);
  return names;
}

Eigen::Isometry3d SimulatedRobot::ObjectPose(const std::string& name) const {
  for (size_t k = 0; k < impl_->objects_.size(); ++k) {
    if (impl_->objects_[k].spec.name == name) return impl_->ObjectPoseNow(k);
  }
  throw DataError(fmt::format("ObjectPose: no object named '{}'", name));
}

Eigen::Isometry3d SimulatedRobot::SimbodyObjectPose(const std::string& name) const {
  const Impl& m = *impl_;
  for (size_t k = 0; k < m.objects_.size(); ++k) {
    if (m.objects_[k].spec.name != name) continue;
    if (!m.gripped_ || *m.gripped_ != k) return m.objects_[k].X_WO;
    const SimTK::State& s = m.state();
    m.system_->realize(s, SimTK::Stage::Position);
    return FromTransform(m.payload_body_->getBodyTransform(s));
  }
  throw DataError(fmt::format("SimbodyObjectPose: no object named '{}'", name));
}

void SimulatedRobot::AddSupport(const std::string& name, const Eigen::Vector3d& size,
                                const Eigen::Isometry3d& X_WS) {
  Impl& m = *impl_;
  if (name.empty()) throw DataError("AddSupport: the support needs a name");
  if (const std::string clash = m.NameClash(name, "support"); !clash.empty()) {
    throw DataError("AddSupport: " + clash);
  }
  if (!(size.minCoeff() > 0.0) || !size.allFinite()) {
    throw DataError(fmt::format("AddSupport: support '{}' needs positive sizes", name));
  }
  if (!X_WS.matrix().allFinite() || std::abs(X_WS.linear()(2, 2)) < 1.0 - 1e-9) {
    throw DataError(
        fmt::format("AddSupport: support '{}' must be horizontal (its z axis vertical)", name));
  }
  m.supports_.push_back({name, size, X_WS});
}

std::vector<std::string> SimulatedRobot::SupportNames() const {
  std::vector<std::string> names;
  for (const SupportRecord& s : impl_->supports_) names.push_back(s.name);
  return names;
}

const std::optional<ReleaseInfo>& SimulatedRobot::LastRelease() const {
  return impl_->last_release_;
}

void SimulatedRobot::SetSetpointObserver(
    std::function<void(double t, const Eigen::VectorXd& setpoint)> observer) {
  impl_->observer_ = std::move(observer);
}

std::optional<std::string> SimulatedRobot::GrippedObject() const {
  if (!impl_->gripped_) return std::nullopt;
  return impl_->objects_[*impl_->gripped_].spec.name;
}

void SimulatedRobot::CommandGripper(bool close) {
  impl_->closing_ = close;
  if (!close) impl_->Detach();
}

MotionResult SimulatedRobot::OpenGripper() {
  Impl& m = *impl_;
  if (m.failed_) return m.FailedResult();
  const double t0 = time();
  CommandGripper(false);
  if (m.model_.gripper) {
    while (m.width_ < m.model_.gripper->max_width && !m.failed_) m.Tick(m.q_sp_, m.tick());
  }
  MotionResult r = m.failed_ ? m.FailedResult() : MotionResult{};
  r.duration = time() - t0;
  return r;
}

MotionResult SimulatedRobot::CloseGripper() {
  Impl& m = *impl_;
  if (m.failed_) return m.FailedResult();
  const double t0 = time();
  CommandGripper(true);
  if (m.model_.gripper) {
    while (!m.gripped_ && m.width_ > m.model_.gripper->min_width && !m.failed_) {
      m.Tick(m.q_sp_, m.tick());
    }
  }
  MotionResult r = m.failed_ ? m.FailedResult() : MotionResult{};
  r.duration = time() - t0;
  return r;
}

double SimulatedRobot::GripperWidth() const { return impl_->width_; }

double SimulatedRobot::GripperCounts() const {
  return impl_->model_.gripper ? impl_->model_.gripper->CountsFromWidth(impl_->width_) : 0.0;
}

MotionResult SimulatedRobot::Advance(double duration) {
  Impl& m = *impl_;
  if (m.failed_) return m.FailedResult();
  const double t0 = time();
  MotionResult r;
  if (duration > 0.0 && !m.Hold(duration)) r = m.FailedResult();
  r.duration = time() - t0;
  return r;
}

TeleopReport SimulatedRobot::StepTeleop(const Eigen::Matrix<double, 6, 1>& V_WT, double period) {
  return impl_->StepTeleop(V_WT, period);
}

MotionResult SimulatedRobot::MoveJoints(const Eigen::VectorXd& q_target,
                                        const MotionLimits& limits) {
  return impl_->MoveJoints(q_target, limits);
}

MotionResult SimulatedRobot::MoveLinear(const Eigen::Isometry3d& X_WT_target,
                                        const MotionLimits& limits) {
  return impl_->MoveLinear(X_WT_target, limits);
}

bool SimulatedRobot::failed() const { return impl_->failed_; }
MotionStatus SimulatedRobot::failure_status() const { return impl_->failure_status_; }
const std::string& SimulatedRobot::failure() const { return impl_->failure_; }
long long SimulatedRobot::num_steps() const { return impl_->steps_; }

}  // namespace rpd::robot
