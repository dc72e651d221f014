#include "framework/execution/execution.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/core/random.h"
#include "framework/induction/plan_check.h"
#include "framework/language/symbolic_state.h"
#include "framework/language/text_format.h"
#include "framework/language/translator.h"
#include "framework/robot/inverse_kinematics.h"
#include "framework/world/relations.h"

namespace rpd::execution {

using language::Atom;
using language::BasicOperation;
using language::Binding;
using language::BoKind;
using language::Condition;
using language::Conjunction;
using language::Literal;
using language::Operator;
using language::Term;

std::string_view OutcomeClassName(OutcomeClass c) {
  switch (c) {
    case OutcomeClass::kSucceeded:
      return "succeeded";
    case OutcomeClass::kNotApplicable:
      return "not_applicable";
    case OutcomeClass::kIkUnreachable:
      return "ik_unreachable";
    case OutcomeClass::kCollision:
      return "collision";
    case OutcomeClass::kGripMissed:
      return "grip_missed";
    case OutcomeClass::kObjectDropped:
      return "object_dropped";
    case OutcomeClass::kGoalNotReached:
      return "goal_not_reached";
    case OutcomeClass::kSimulationFailed:
      return "simulation_failed";
  }
  return "?";
}

SelectionPolicy ParseSelectionPolicy(std::string_view name) {
  if (name == "greedy") return SelectionPolicy::kGreedy;
  if (name == "cost") return SelectionPolicy::kCost;
  throw ConfigError(fmt::format("selection: expected one of [greedy, cost]; got '{}'", name));
}

InstantiationPolicy ParseInstantiationPolicy(std::string_view name) {
  if (name == "first") return InstantiationPolicy::kFirst;
  if (name == "random") return InstantiationPolicy::kRandom;
  if (name == "cheapest") return InstantiationPolicy::kCheapest;
  throw ConfigError(
      fmt::format("instantiation: expected one of [first, random, cheapest]; got '{}'", name));
}

ExecutablePlan FromStored(const induction::StoredPlan& stored) {
  return ExecutablePlan{stored.file, stored.entry};
}

std::vector<ExecutablePlan> LoadPlans(const induction::KnowledgeBase& kb) {
  std::vector<ExecutablePlan> plans;
  for (const auto& e : kb.entries()) plans.push_back(ExecutablePlan{kb.Load(e.name), e});
  return plans;
}

// ---------------------------------------------------------------- phase 1: goal vs postcondition

namespace {

// Extends `b` so that plan literal `p` (plan variables) equals goal literal `g` (goal variables
// match anything). false when impossible.
bool MatchLiteral(const Literal& p, const Literal& g, Binding* b) {
  if (p.negated != g.negated || p.atom.predicate != g.atom.predicate ||
      p.atom.args.size() != g.atom.args.size()) {
    return false;
  }
  Binding out = *b;
  for (size_t i = 0; i < p.atom.args.size(); ++i) {
    const Term& pt = p.atom.args[i];
    const Term& gt = g.atom.args[i];
    if (gt.is_variable()) continue;
    if (pt.is_variable()) {
      auto it = out.find(pt.name());
      if (it == out.end()) {
        out[pt.name()] = gt;
      } else if (!language::TermsMatch(it->second, gt)) {
        return false;
      }
    } else if (!language::TermsMatch(pt, gt)) {
      return false;
    }
  }
  *b = std::move(out);
  return true;
}

bool MatchAll(const Conjunction& post, const std::vector<const Literal*>& goal, size_t k,
              Binding* b) {
  if (k == goal.size()) return true;
  for (const Literal& p : post) {
    Binding trial = *b;
    if (MatchLiteral(p, *goal[k], &trial) && MatchAll(post, goal, k + 1, &trial)) {
      *b = std::move(trial);
      return true;
    }
  }
  return false;
}

}  // namespace

std::optional<Binding> MatchGoal(const Condition& post, const Condition& goal) {
  for (const Conjunction& gd : goal.disjuncts()) {
    std::vector<const Literal*> wanted;
    for (const Literal& l : gd) {
      if (!l.negated) wanted.push_back(&l);
    }
    for (const Conjunction& pd : post.disjuncts()) {
      Binding b;
      if (MatchAll(pd, wanted, 0, &b)) return b;
    }
  }
  return std::nullopt;
}

// ---------------------------------------------------------------- the executor

namespace {

Eigen::Isometry3d ToIsometry(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = language::ToolDownOrientation().toRotationMatrix();
  X.translation() = p;
  return X;
}

// the pose as an isometry (ToIsometry above is the tool pointing down at a point)
Eigen::Isometry3d IsometryOf(const world::Pose& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = X.rotation.toRotationMatrix();
  out.translation() = X.position;
  return out;
}

world::Pose ToolPose(const Eigen::Vector3d& p) {
  return world::Pose(p, language::ToolDownOrientation());
}

Eigen::VectorXd PumaSeed(int n) {
  Eigen::VectorXd seed = Eigen::VectorXd::Zero(n);
  if (n == 6) seed << 0.8, 0.5, -1.8, 0.0, 1.3, 0.0;
  return seed;
}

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
  virtual MoveReport Move(BoKind kind, const Eigen::Vector3d& from, const Eigen::Vector3d& to) = 0;
  // The gripped object's name or nullopt; `w` is the world model before the grip.
  virtual std::optional<std::string> Grip(const world::World& w, double* duration) = 0;
  virtual void Ungrip(double* duration) = 0;
  // The pose of a released object (reference point), when the backend knows it.
  virtual std::optional<world::Pose> ObjectPose(const world::World& w, const std::string& name) = 0;
  // A failure of the last Grip or Ungrip (the simulated robot stopped), once.
  virtual std::optional<MoveReport> TakeFailure() { return std::nullopt; }
};

class SymbolicBackend final : public Backend {
 public:
  SymbolicBackend(const ExecutionOptions& o, bool check_ik) : o_(o), check_ik_(check_ik) {}
  MoveReport Start(const world::World& w) override {
    if (!check_ik_) return {};
    q_ = PumaSeed(o_.robot->chain.num_joints());
    return Reach(w.manipulator().X_WT.position, "the initial tool pose");
  }
  MoveReport Move(BoKind kind, const Eigen::Vector3d& from, const Eigen::Vector3d& to) override {
    MoveReport r;
    r.duration = (to - from).norm() / o_.estimate_speed;
    if (!check_ik_) return r;
    const bool linear = kind != BoKind::kTransfer;
    const int n = linear ? std::max(1, int(std::ceil((to - from).norm() / 0.02))) : 1;
    for (int i = 1; i <= n; ++i) {
      const Eigen::Vector3d p = from + (to - from) * (double(i) / n);
      MoveReport ik = Reach(p, fmt::format("{} target", language::BoName(kind)));
      if (!ik.ok) return ik;
    }
    return r;
  }
  std::optional<std::string> Grip(const world::World& w, double* duration) override {
    *duration = o_.estimate_grip_time;
    return world::FindObjectAtTool(w, o_.relations);
  }
  void Ungrip(double* duration) override { *duration = o_.estimate_grip_time; }
  std::optional<world::Pose> ObjectPose(const world::World&, const std::string&) override {
    return std::nullopt;
  }

 private:
  MoveReport Reach(const Eigen::Vector3d& p, const std::string& what) {
    const robot::IkResult ik = robot::SolveIk(*o_.robot, ToIsometry(p), q_);
    if (!ik.ok()) {
      return {false, OutcomeClass::kIkUnreachable,
              fmt::format("{} {} mm: {}", what, world::FormatPositionMm(p), ik.reason), 0.0};
    }
    q_ = ik.q;
    return {};
  }
  const ExecutionOptions& o_;
  bool check_ik_;
  Eigen::VectorXd q_;
};

class SimulationBackend final : public Backend {
 public:
  explicit SimulationBackend(const ExecutionOptions& o) : o_(o) {}
  MoveReport Start(const world::World& w) override {
    const Eigen::VectorXd seed = PumaSeed(o_.robot->chain.num_joints());
    const robot::IkResult ik =
        robot::SolveIk(*o_.robot, ToIsometry(w.manipulator().X_WT.position), seed);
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
  MoveReport Move(BoKind kind, const Eigen::Vector3d&, const Eigen::Vector3d& to) override {
    const double t0 = robot_->time();
    robot::MotionResult r;
    if (kind == BoKind::kTransfer) {
      const robot::IkResult ik = robot::SolveIk(*o_.robot, ToIsometry(to), robot_->q());
      if (!ik.ok()) {
        return {false, OutcomeClass::kIkUnreachable,
                fmt::format("transfer target {} mm: {}", world::FormatPositionMm(to), ik.reason),
                0.0};
      }
      r = robot_->MoveJoints(ik.q, o_.limits);
    } else {
      r = robot_->MoveLinear(ToIsometry(to), o_.limits);
    }
    MoveReport out;
    out.duration = robot_->time() - t0;
    const std::string move =
        fmt::format("{} to {} mm", language::BoName(kind), world::FormatPositionMm(to));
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

// Runs BOs on a world model that mirrors the backend.
class Executor {
 public:
  Executor(const world::World& initial, const ExecutionOptions& o, Backend* backend)
      : w_(initial), o_(o), backend_(backend) {
    collision_options_ = o.relations;
    collision_options_.contact_margin = std::max(o.relations.contact_margin, 1e-3);
  }

  bool Start() {
    w_.SetToolPose(ToolPose(w_.manipulator().X_WT.position));
    const MoveReport r = backend_->Start(w_);
    if (!r.ok) return Abort(r.failure, r.reason);
    return true;
  }

  // A demonstrated depart or transfer height that lies just beyond the arm's reach (a person's
  // lift overshoots at full stretch; the demonstrated arm got there, the IK's boundary is a
  // hair closer) is lowered to the highest reachable one, by at most max_reach_lowering: the
  // move still lifts and travels, and the collision check judges the lower path. Approaches and
  // the places themselves are never moved.
  Eigen::Vector3d WithinReach(BoKind kind, const Eigen::Vector3d& from,
                              const Eigen::Vector3d& to) const {
    if (o_.robot == nullptr || (kind != BoKind::kDepart && kind != BoKind::kTransfer)) return to;
    const Eigen::VectorXd seed = PumaSeed(o_.robot->chain.num_joints());
    const auto reachable = [&](const Eigen::Vector3d& p) {
      return robot::SolveIk(*o_.robot, ToIsometry(p), seed).ok();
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

  // false when the run is aborted (outcome set).
  bool Step(const BasicOperation& bo) {
    program_.push_back(bo);
    if (bo.is_motion()) {
      if (bo.destination.kind() != Term::Kind::kFrame) {
        return Abort(OutcomeClass::kGoalNotReached,
                     "a motion without a frame: " + language::FormatBasicOperation(bo));
      }
      const Eigen::Vector3d from = w_.manipulator().X_WT.position;
      const Eigen::Vector3d to = WithinReach(bo.kind, from, bo.destination.position());
      if (!CheckPath(from, to)) return false;
      const MoveReport r = backend_->Move(bo.kind, from, to);
      time_ += r.duration;
      if (!r.ok) return Abort(r.failure, r.reason);
      path_length_ += (to - from).norm();
      w_.SetToolPose(ToolPose(to));
      return true;
    }
    double duration = 0.0;
    if (bo.kind == BoKind::kGrip) {
      const std::optional<std::string> got = backend_->Grip(w_, &duration);
      time_ += duration;
      if (auto f = backend_->TakeFailure()) return Abort(f->failure, f->reason);
      if (!got) {
        if (!missed_) {
          missed_ = fmt::format("grip at {} mm closed on nothing",
                                world::FormatPositionMm(w_.manipulator().X_WT.position));
        }
        return true;
      }
      if (!w_.manipulator().held) {
        w_.Attach(*got);
      }
      return true;
    }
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

  bool Abort(OutcomeClass c, std::string reason) {
    if (!aborted_) {
      aborted_ = c;
      reason_ = std::move(reason);
    }
    return false;
  }

  const world::World& world() const { return w_; }
  world::World& mutable_world() { return w_; }
  language::Program& program() { return program_; }
  double path_length() const { return path_length_; }
  double time() const { return time_; }
  const std::optional<OutcomeClass>& aborted() const { return aborted_; }
  const std::string& reason() const { return reason_; }
  const std::optional<std::string>& missed() const { return missed_; }
  const std::optional<std::string>& dropped() const { return dropped_; }

 private:
  // The held object (and the tool tip) along the straight line from -> to against every support
  // and container.
  bool CheckPath(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    const double d = (to - from).norm();
    const int n = std::max(1, int(std::ceil(d / o_.collision_step)));
    const world::Shape tip = world::Shape::Box(0.004, 0.004, 0.004);
    const std::optional<std::string>& held = w_.manipulator().held;
    const world::Object* held_obj = held ? w_.FindObject(*held) : nullptr;
    for (int i = 1; i <= n; ++i) {
      const Eigen::Vector3d p = from + (to - from) * (double(i) / n);
      const world::Pose X_WT = ToolPose(p);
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

  world::World w_;
  const ExecutionOptions& o_;
  world::RelationOptions collision_options_;
  Backend* backend_;
  language::Program program_;
  double path_length_ = 0.0;
  double time_ = 0.0;
  std::optional<OutcomeClass> aborted_;
  std::string reason_;
  std::optional<std::string> missed_;
  std::optional<std::string> dropped_;
};

// ---------------------------------------------------------------- sequencing

size_t Choose(size_t n, InstantiationPolicy policy, core::RandomGenerator* rng) {
  if (n <= 1 || policy != InstantiationPolicy::kRandom || rng == nullptr) return 0;
  return static_cast<size_t>(core::UniformInt(*rng, 0, static_cast<std::int64_t>(n) - 1));
}

void Merge(const Binding& from, Binding* into) {
  for (const auto& [k, v] : from) into->emplace(k, v);
}

std::vector<Literal> AllLiterals(const Condition& c) {
  std::vector<Literal> out;
  for (const Conjunction& d : c.disjuncts()) out.insert(out.end(), d.begin(), d.end());
  return out;
}

class Sequencer {
 public:
  Sequencer(const ExecutablePlan& plan, const ExecutionOptions& o, Executor* ex,
            core::RandomGenerator* rng)
      : plan_(plan), o_(o), ex_(ex), rng_(rng) {}

  bool Run(const Binding& binding) {
    Binding b = binding;
    return RunBody(plan_.main().body, &b);
  }
  SequencedProgram& out() { return out_; }

 private:
  language::SymbolicState State() const { return induction::StateOf(ex_->world(), o_.relations); }

  std::vector<Binding> Bindings(const Condition& c) const {
    language::UnifyOptions uo;
    uo.max_bindings = o_.max_bindings;
    const world::World& w = ex_->world();
    return language::Unify(c, induction::StateOf(w, o_.relations), uo);
  }

  bool RunBody(const std::vector<Operator>& body, Binding* b) {
    for (const Operator& op : body) {
      if (!RunOp(op, b, nullptr, nullptr)) return false;
    }
    return true;
  }

  bool RunOp(const Operator& op, Binding* b, const Condition* loop, const Binding* loop_binding) {
    switch (op.kind) {
      case Operator::Kind::kBasic: {
        BasicOperation bo = op.basic;
        if (bo.object) bo.object = Substitute(*bo.object, *b);
        return ex_->Step(bo);
      }
      case Operator::Kind::kPlan:
        return RunBody(op.body, b);
      case Operator::Kind::kCall:
        return RunCall(op, *b, loop, loop_binding);
      case Operator::Kind::kIf: {
        const auto bs = Bindings(language::Substitute(op.condition, *b));
        if (!bs.empty()) {
          ++out_.branches_taken;
          Merge(bs[Choose(bs.size(), o_.instantiation, rng_)], b);
          return RunBody(op.body, b);
        }
        ++out_.branches_skipped;
        return RunBody(op.else_body, b);
      }
      case Operator::Kind::kWhile:
      case Operator::Kind::kRepeat: {
        const bool is_while = op.kind == Operator::Kind::kWhile;
        for (int it = 0;; ++it) {
          if (it >= o_.max_loop_iterations) {
            return ex_->Abort(OutcomeClass::kGoalNotReached,
                              fmt::format("the loop did not end after {} iterations", it));
          }
          const Condition c = language::Substitute(op.condition, *b);
          Binding lb;
          if (is_while) {
            const auto bs = Bindings(c);
            if (bs.empty()) break;
            lb = bs[Choose(bs.size(), o_.instantiation, rng_)];
          }
          ++out_.loop_iterations;
          Binding iteration = *b;
          for (const Operator& step : op.body) {
            if (!RunOp(step, &iteration, &op.condition, is_while ? &lb : nullptr)) return false;
          }
          if (!is_while && !Bindings(c).empty()) break;
        }
        return true;
      }
    }
    return true;
  }

  static Term Substitute(const Term& t, const Binding& b) {
    if (!t.is_variable()) return t;
    auto it = b.find(t.name());
    return it == b.end() ? t : it->second;
  }

  const ExecutablePlan* FindMacro(const std::string& name) const {
    if (o_.macros == nullptr) return nullptr;
    for (const ExecutablePlan& p : *o_.macros) {
      if (!p.file.plans.empty() && p.main().name == name) return &p;
    }
    return nullptr;
  }

  // A stored plan called as a macro: its parameters from the call's arguments, its precondition
  // unified with the world as it is now (one binding chosen as for a branch), then its body run
  // with its own group data (the knowledge-base entry) on the same executor.
  bool RunMacro(const ExecutablePlan& macro, const Operator& call, const Binding& b) {
    if (depth_ >= o_.max_macro_depth) {
      return ex_->Abort(
          OutcomeClass::kGoalNotReached,
          fmt::format("macro {}: calls nested deeper than {}", call.name, o_.max_macro_depth));
    }
    const Operator& main = macro.main();
    Binding mb;
    for (size_t i = 0; i < main.params.size() && i < call.args.size(); ++i) {
      const Term t = Substitute(call.args[i], b);
      if (!t.is_variable()) mb[main.params[i]] = t;
    }
    const Condition pre = language::Substitute(main.pre, mb);
    const auto bs = Bindings(pre);
    if (bs.empty()) {
      return ex_->Abort(OutcomeClass::kGoalNotReached,
                        fmt::format("macro {}: precondition {} does not hold when it is reached",
                                    call.name, language::FormatCondition(pre)));
    }
    Merge(bs[Choose(bs.size(), o_.instantiation, rng_)], &mb);
    Sequencer inner(macro, o_, ex_, rng_);
    inner.depth_ = depth_ + 1;
    const bool ok = inner.Run(mb);
    const SequencedProgram& in = inner.out();
    out_.groups.insert(out_.groups.end(), in.groups.begin(), in.groups.end());
    out_.branches_taken += in.branches_taken;
    out_.branches_skipped += in.branches_skipped;
    out_.loop_iterations += in.loop_iterations;
    return ok;
  }

  bool RunCall(const Operator& call, const Binding& b, const Condition* loop,
               const Binding* loop_binding) {
    const Operator* group = plan_.file.Find(call.name);
    if (group == nullptr) {
      if (const ExecutablePlan* macro = FindMacro(call.name)) return RunMacro(*macro, call, b);
      return ex_->Abort(OutcomeClass::kGoalNotReached,
                        "no plan named " + call.name + " in the plan's file or the knowledge base");
    }
    Binding gb;
    for (size_t i = 0; i < group->params.size() && i < call.args.size(); ++i) {
      const Term t = Substitute(call.args[i], b);
      if (!t.is_variable()) gb[group->params[i]] = t;
    }
    if (loop != nullptr && loop_binding != nullptr) {
      for (const auto& [lv, gv] : induction::MapLoopVariables(*loop, *group)) {
        auto it = loop_binding->find(lv);
        if (it != loop_binding->end()) gb.emplace(gv, it->second);
      }
    }
    const induction::KnowledgeGroup* kg = nullptr;
    for (const auto& g : plan_.entry.groups) {
      if (g.plan == call.name) kg = &g;
    }
    if (kg == nullptr) {  // not a group: run its body with the arguments bound
      return RunBody(group->body, &gb);
    }
    return RunGroup(*group, *kg, &gb);
  }

  // Where the group's object goes in compartment c: its place point when that is free, else the
  // free spot nearest to it on the compartment's floor (a bin takes several parts: "any place in
  // the bin will do"), searched on a 5 mm grid with the object's footprint inside the floor. The
  // place point itself when nothing is free (the collision check then reports it).
  Eigen::Vector3d FreePlaceIn(const world::CompartmentRef& c, const Binding& gb,
                              const induction::KnowledgeGroup& kg) const {
    const world::World& w = ex_->world();
    const Eigen::Vector3d place = c.PlacePose().position;
    const std::string object = gb.at(kg.object).name();
    const world::Object* obj = w.FindObject(object);
    if (obj == nullptr) return place;
    const std::vector<std::string> ignore = {object};
    if (world::HasSpace(w, obj->type, place, o_.relations, ignore)) return place;
    const world::Aabb box = world::ComputeAabb(obj->shape, world::Pose(Eigen::Vector3d::Zero()));
    const Eigen::Vector2d half = 0.5 * (box.max - box.min).head<2>();
    const Eigen::Vector2d room = 0.5 * c.compartment->size.head<2>() - half;
    if (room.minCoeff() < 0.0) return place;
    const world::Pose floor = c.FloorPose();
    const double step = 0.005;
    std::optional<Eigen::Vector3d> best;
    double best_distance = std::numeric_limits<double>::infinity();
    for (double x = -room.x(); x <= room.x() + 1e-9; x += step) {
      for (double y = -room.y(); y <= room.y() + 1e-9; y += step) {
        Eigen::Vector3d p = floor * Eigen::Vector3d(x, y, 0.0);
        p.z() = place.z();
        const double d = (p - place).norm();
        if (d < best_distance && world::HasSpace(w, obj->type, p, o_.relations, ignore)) {
          best = p;
          best_distance = d;
        }
      }
    }
    return best ? *best : place;
  }

  // The target place of a group: in(O, C) with C a known compartment (its place point, or the
  // nearest free spot in it), else position(O, p) ground, else the demonstrated place.
  Eigen::Vector3d TargetPlace(const Operator& group, const induction::KnowledgeGroup& kg,
                              Binding* gb) const {
    const Condition post = language::Substitute(group.post, *gb);
    const world::World& w = ex_->world();
    std::optional<Eigen::Vector3d> place;
    for (const Literal& l : AllLiterals(post)) {
      if (l.negated || l.atom.args.size() != 2) continue;
      const Term& o = l.atom.args[0];
      if (o.is_variable() || o.name() != gb->at(kg.object).name()) continue;
      const Term& t = l.atom.args[1];
      if (l.atom.predicate == "in" && t.is_symbol()) {
        if (auto c = w.FindCompartment(t.name())) place = FreePlaceIn(*c, *gb, kg);
      }
    }
    if (!place) {
      for (const Literal& l : AllLiterals(post)) {
        if (l.negated || l.atom.predicate != "position" || l.atom.args.size() != 2) continue;
        if (l.atom.args[1].kind() == Term::Kind::kPosition && !l.atom.args[0].is_variable() &&
            l.atom.args[0].name() == gb->at(kg.object).name()) {
          place = l.atom.args[1].position();
        }
      }
    }
    if (!place) place = kg.place;
    // bind a variable target position (position(?o,?p)) to the place
    for (const Literal& l : AllLiterals(post)) {
      if (!l.negated && l.atom.predicate == "position" && l.atom.args.size() == 2 &&
          l.atom.args[1].is_variable() && !l.atom.args[0].is_variable() &&
          l.atom.args[0].name() == gb->at(kg.object).name()) {
        gb->emplace(l.atom.args[1].name(), Term::Position(*place));
      }
    }
    return *place;
  }

  bool RunGroup(const Operator& group, const induction::KnowledgeGroup& kg, Binding* gb) {
    if (!gb->count(kg.object)) {  // instantiate the group's object now, on the current world
      Condition pre = language::Substitute(group.pre, *gb);
      pre = language::DropLiterals(
          pre, [](const Literal& l) { return l.atom.predicate == "space" && !l.negated; });
      const auto bs = Bindings(pre);
      if (bs.empty()) {
        return ex_->Abort(OutcomeClass::kGoalNotReached,
                          fmt::format("{}: no object satisfies {} when it is reached", group.name,
                                      language::FormatCondition(pre)));
      }
      Merge(bs[Choose(bs.size(), o_.instantiation, rng_)], gb);
    }
    const Term object = gb->at(kg.object);
    const world::Object* obj = ex_->world().FindObject(object.name());
    if (obj == nullptr) {
      return ex_->Abort(OutcomeClass::kGoalNotReached,
                        fmt::format("{}: no object {} in the world", group.name, object.name()));
    }
    const Eigen::Vector3d pick = obj->X_WO.position;
    const Eigen::Vector3d place = TargetPlace(group, kg, gb);
    // the group's precondition on the current world (space at the target included); a space
    // literal at the demonstrated place asks for room where the object will go, which is the
    // chosen target (another spot of a bin that already holds the demonstrated one)
    std::vector<Conjunction> pre_disjuncts;
    const Condition pre_bound = language::Substitute(group.pre, *gb);
    for (Conjunction d : pre_bound.disjuncts()) {
      for (Literal& l : d) {
        if (!l.negated && l.atom.predicate == "space" && l.atom.args.size() == 2 &&
            l.atom.args[1].kind() == Term::Kind::kPosition &&
            (l.atom.args[1].position() - kg.place).norm() <= world::kPositionTolerance) {
          l.atom.args[1] = Term::Position(place);
        }
      }
      pre_disjuncts.push_back(std::move(d));
    }
    const Condition pre_here = Condition::FromDisjuncts(std::move(pre_disjuncts));
    if (!language::Holds(pre_here, State())) {
      return ex_->Abort(OutcomeClass::kGoalNotReached,
                        fmt::format("{}: precondition {} does not hold when it is reached",
                                    group.name, language::FormatCondition(pre_here)));
    }
    // demonstrated pick: the TCP at the grip minus the grasp offset
    const std::vector<Operator>& body = group.body;
    int grip = -1;
    for (size_t k = 0; k < body.size(); ++k) {
      if (body[k].kind == Operator::Kind::kBasic && body[k].basic.kind == BoKind::kGrip) {
        grip = static_cast<int>(k);
        break;
      }
    }
    Eigen::Vector3d pick_demo = pick;
    for (int k = grip - 1; k >= 0; --k) {
      if (body[k].kind == Operator::Kind::kBasic && body[k].basic.is_motion() &&
          body[k].basic.destination.kind() == Term::Kind::kFrame) {
        pick_demo = body[k].basic.destination.position() - kg.grasp_offset;
        break;
      }
    }
    ExecutedGroup eg;
    eg.plan = group.name;
    eg.object = object.name();
    eg.from = pick;
    bool place_phase = false;
    for (size_t k = 0; k < body.size(); ++k) {
      if (body[k].kind != Operator::Kind::kBasic) {
        if (!RunOp(body[k], gb, nullptr, nullptr)) return false;
        continue;
      }
      BasicOperation bo = body[k].basic;
      if (grip >= 0 && int(k) > grip && bo.kind == BoKind::kTransfer) place_phase = true;
      if (bo.is_motion()) {
        if (bo.destination.kind() != Term::Kind::kFrame) {
          return ex_->Abort(OutcomeClass::kGoalNotReached,
                            "a motion without a frame in " + group.name);
        }
        language::Frame f = bo.destination.frame();
        f.p_WT = f.p_WT - (place_phase ? kg.place : pick_demo) + (place_phase ? place : pick);
        bo.source = Term::FrameTerm(language::Frame{ex_->world().manipulator().X_WT.position, {}});
        bo.destination = Term::FrameTerm(f);
      } else {
        bo.object = object;
        bo.selection = Condition::True();
        bo.frame.reset();
      }
      if (!ex_->Step(bo)) return false;
    }
    eg.to = ex_->world().GetObject(object.name()).X_WO.position;
    out_.groups.push_back(eg);
    return true;
  }

  const ExecutablePlan& plan_;
  const ExecutionOptions& o_;
  Executor* ex_;
  core::RandomGenerator* rng_;
  SequencedProgram out_;
  int depth_ = 0;  // of macro calls
};

// The bindings that make `goal` true in `state` and map distinct variables to distinct terms
// (?cub1 and ?cub2 stand for two cubes).
std::vector<language::Binding> InjectiveBindings(const Condition& goal,
                                                 const language::SymbolicState& state) {
  std::vector<language::Binding> out;
  for (language::Binding& b : language::Unify(goal, state)) {
    std::set<std::string> terms;
    for (const auto& [variable, term] : b) terms.insert(language::FormatTerm(term));
    if (terms.size() == b.size()) out.push_back(std::move(b));
  }
  return out;
}

std::set<std::string> GoalSymbols(const Condition& goal) {
  std::set<std::string> out;
  for (const Literal& l : AllLiterals(goal)) {
    for (const Term& t : l.atom.args) {
      if (t.is_symbol()) out.insert(t.name());
    }
  }
  return out;
}

// A manipulation is needed when its object is named by the goal, or takes one of the goal's
// variables in a binding that makes the goal true at the end (`satisfying`, InjectiveBindings: a
// generalized goal, the cubes a loop put into the slots), or when it frees a later
// manipulation's place.
void MarkNeedless(const world::World& initial, const Condition& goal,
                  const std::vector<language::Binding>& satisfying,
                  const world::RelationOptions& options, SequencedProgram* seq) {
  std::set<std::string> symbols = GoalSymbols(goal);
  for (const language::Binding& b : satisfying) {
    for (const auto& [variable, term] : b) {
      if (term.is_symbol()) symbols.insert(term.name());
    }
  }
  auto& gs = seq->groups;
  for (size_t i = 0; i < gs.size(); ++i) {
    if (symbols.count(gs[i].object)) continue;
    const world::Object* oi = initial.FindObject(gs[i].object);
    bool freed = false;
    for (size_t j = i + 1; j < gs.size() && oi != nullptr && !freed; ++j) {
      const world::Object* oj = initial.FindObject(gs[j].object);
      if (oj == nullptr) continue;
      freed =
          world::SpaceRegionsOverlap(initial, oi->type, gs[i].from, oj->type, gs[j].to, options);
    }
    gs[i].needless = !freed;
  }
}

ExecutionOutcome Finish(Executor& ex, SequencedProgram seq, const world::World& initial,
                        const Condition& goal, const ExecutionOptions& o,
                        std::chrono::steady_clock::time_point t0) {
  ExecutionOutcome out;
  out.applicable = true;
  seq.program = ex.program();
  const std::vector<language::Binding> satisfying =
      InjectiveBindings(goal, induction::StateOf(ex.world(), o.relations));
  MarkNeedless(initial, goal, satisfying, o.relations, &seq);
  for (const auto& g : seq.groups) out.needless_manipulations += g.needless ? 1 : 0;
  out.sequenced = std::move(seq);
  out.path_length = ex.path_length();
  out.execution_time = ex.time();
  out.final_world = ex.world();
  if (ex.aborted()) {
    out.outcome = *ex.aborted();
    out.reason = ex.reason();
  } else if (ex.dropped()) {
    out.outcome = OutcomeClass::kObjectDropped;
    out.reason = *ex.dropped();
  } else if (ex.missed()) {
    out.outcome = OutcomeClass::kGripMissed;
    out.reason = *ex.missed();
  } else if (!satisfying.empty()) {
    out.outcome = OutcomeClass::kSucceeded;
    out.succeeded = true;
  } else {
    out.outcome = OutcomeClass::kGoalNotReached;
    out.reason = "the goal does not hold in the final world: " + language::FormatCondition(goal);
  }
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::unique_ptr<Backend> MakeBackend(const ExecutionOptions& o, bool dry_run) {
  if (!dry_run && o.simulate) {
    if (o.robot == nullptr) {
      throw ConfigError("execution: simulate is set but no robot model is given");
    }
    return std::make_unique<SimulationBackend>(o);
  }
  return std::make_unique<SymbolicBackend>(o, !dry_run && o.robot != nullptr);
}

ExecutionOutcome RunInstantiated(const ExecutablePlan& plan, const Binding& binding,
                                 const world::World& world, const Condition& goal,
                                 const ExecutionOptions& o, bool dry_run) {
  const auto t0 = std::chrono::steady_clock::now();
  auto backend = MakeBackend(o, dry_run);
  Executor ex(world, o, backend.get());
  core::RandomGenerator rng = core::DeriveStream(o.seed, o.key, "sequencing");
  Sequencer seq(plan, o, &ex, &rng);
  if (ex.Start()) seq.Run(binding);
  ExecutionOutcome out = Finish(ex, std::move(seq.out()), world, goal, o, t0);
  out.plan = plan.main().name;
  return out;
}

double EstimateCost(const ExecutablePlan& plan, const Binding& b, const world::World& world,
                    const Condition& goal, const ExecutionOptions& o) {
  const ExecutionOutcome r = RunInstantiated(plan, b, world, goal, o, /*dry_run=*/true);
  if (r.outcome != OutcomeClass::kSucceeded) return std::numeric_limits<double>::infinity();
  return r.path_length;
}

}  // namespace

// ---------------------------------------------------------------- selection

Selection SelectPlan(const std::vector<ExecutablePlan>& plans, const world::World& world,
                     const Condition& goal, const ExecutionOptions& options) {
  ExecutionOptions o = options;
  if (o.macros == nullptr) o.macros = &plans;
  Selection best;
  best.estimated_cost = std::numeric_limits<double>::infinity();
  const language::SymbolicState state = induction::StateOf(world, o.relations);
  core::RandomGenerator rng = core::DeriveStream(o.seed, o.key, "instantiation");
  language::UnifyOptions uo;
  uo.max_bindings = o.max_bindings;
  for (size_t i = 0; i < plans.size(); ++i) {
    const Operator& main = plans[i].main();
    const std::optional<Binding> initial = MatchGoal(main.post, goal);
    if (!initial) continue;
    ++best.goal_matches;
    std::vector<Binding> bs;
    const Condition pre = language::Substitute(main.pre, *initial);
    for (const Conjunction& d : pre.disjuncts()) {
      for (Binding& b : language::Unify(d, state, {}, uo)) {
        Merge(*initial, &b);
        bs.push_back(std::move(b));
      }
    }
    if (bs.empty()) continue;
    std::sort(bs.begin(), bs.end(), [](const Binding& a, const Binding& b) {
      return language::CompareBindings(a, b) < 0;
    });
    bs.erase(std::unique(bs.begin(), bs.end(),
                         [](const Binding& a, const Binding& b) {
                           return language::CompareBindings(a, b) == 0;
                         }),
             bs.end());
    ++best.applicable_plans;
    size_t chosen = 0;
    double cost = 0.0;
    if (o.instantiation == InstantiationPolicy::kCheapest) {
      cost = std::numeric_limits<double>::infinity();
      for (size_t k = 0; k < bs.size() && k < o.max_bindings; ++k) {
        const double c = EstimateCost(plans[i], bs[k], world, goal, o);
        if (c < cost) {
          cost = c;
          chosen = k;
        }
      }
    } else {
      chosen = Choose(bs.size(), o.instantiation, &rng);
      if (o.selection == SelectionPolicy::kCost) {
        cost = EstimateCost(plans[i], bs[chosen], world, goal, o);
      }
    }
    if (best.plan_index < 0 || cost < best.estimated_cost) {
      best.applicable = true;
      best.plan_index = static_cast<int>(i);
      best.binding = bs[chosen];
      best.bindings = bs.size();
      best.estimated_cost = cost;
    }
    if (o.selection == SelectionPolicy::kGreedy) break;
  }
  if (!best.applicable) {
    best.reason =
        best.goal_matches == 0
            ? fmt::format("no plan's postcondition matches the goal ({} plans)", plans.size())
            : fmt::format(
                  "the precondition of none of the {} plans matching the goal "
                  "holds in the world",
                  best.goal_matches);
  }
  return best;
}

// ---------------------------------------------------------------- entry points

ExecutionOutcome ExecuteInstantiated(const ExecutablePlan& plan, const Binding& binding,
                                     const world::World& world, const Condition& goal,
                                     const ExecutionOptions& options) {
  return RunInstantiated(plan, binding, world, goal, options, /*dry_run=*/false);
}

ExecutionOutcome ExecuteInWorld(const std::vector<ExecutablePlan>& plans, const world::World& world,
                                const Condition& goal, const ExecutionOptions& given) {
  ExecutionOptions options = given;
  if (options.macros == nullptr) options.macros = &plans;
  const auto t0 = std::chrono::steady_clock::now();
  const Selection s = SelectPlan(plans, world, goal, options);
  if (!s.applicable) {
    ExecutionOutcome out;
    out.outcome = OutcomeClass::kNotApplicable;
    out.reason = s.reason;
    out.final_world = world;
    out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }
  ExecutionOutcome out = ExecuteInstantiated(plans[s.plan_index], s.binding, world, goal, options);
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

ExecutionOutcome ExecutePlanInWorld(const ExecutablePlan& plan, const world::World& world,
                                    const Condition& goal, const ExecutionOptions& options) {
  return ExecuteInWorld(std::vector<ExecutablePlan>{plan}, world, goal, options);
}

ExecutionOutcome ExecuteProgram(const language::Program& program, const world::World& world,
                                const Condition& goal, const ExecutionOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  auto backend = MakeBackend(options, false);
  Executor ex(world, options, backend.get());
  if (ex.Start()) {
    for (const BasicOperation& bo : program) {
      if (!ex.Step(bo)) break;
    }
  }
  ExecutionOutcome out = Finish(ex, SequencedProgram{}, world, goal, options, t0);
  out.plan = "program";
  return out;
}

language::Program DirectRepetitionProgram(const induction::BoSequence& demonstration) {
  language::Program p;
  for (const induction::DemoBo& bo : demonstration) {
    if (bo.kind == BoKind::kGrip || bo.kind == BoKind::kUngrip) {
      p.push_back(BasicOperation::Grip(bo.kind, language::Frame{bo.p_end_W, {}},
                                       std::isnan(bo.grip_counts) ? 0.0 : bo.grip_counts));
    } else {
      p.push_back(BasicOperation::Motion(bo.kind, language::Frame{bo.p_start_W, {}},
                                         language::Frame{bo.p_end_W, {}}));
    }
  }
  return p;
}

ExecutionOutcome ExecuteDirectRepetition(const induction::BoSequence& demonstration,
                                         const world::World& world, const Condition& goal,
                                         const ExecutionOptions& options) {
  ExecutionOutcome out =
      ExecuteProgram(DirectRepetitionProgram(demonstration), world, goal, options);
  out.plan = "direct_repetition";
  return out;
}

std::string ValIIProgram(const language::Program& program, std::string_view name) {
  return language::ValIITranslator().Translate(program, name);
}

// ---------------------------------------------------------------- metrics

AggregateMetrics Aggregate(const std::vector<ExecutionOutcome>& outcomes,
                           const std::vector<LabelledWorld>& worlds) {
  AggregateMetrics m;
  double path = 0.0, time = 0.0;
  for (size_t i = 0; i < outcomes.size(); ++i) {
    const ExecutionOutcome& o = outcomes[i];
    ++m.worlds;
    ++m.outcomes[std::string(OutcomeClassName(o.outcome))];
    m.applicable += o.applicable ? 1 : 0;
    m.needless_manipulations += o.needless_manipulations;
    if (o.succeeded) {
      ++m.succeeded;
      path += o.path_length;
      time += o.execution_time;
    }
    if (o.outcome == OutcomeClass::kNotApplicable) {
      ++m.refused;
      const std::optional<bool> feasible = i < worlds.size() ? worlds[i].feasible : std::nullopt;
      if (feasible && !*feasible) ++m.correctly_refused;
      if (feasible && *feasible) ++m.wrongly_refused;
    }
  }
  if (m.succeeded > 0) {
    m.mean_path_length = path / m.succeeded;
    m.mean_execution_time = time / m.succeeded;
  }
  return m;
}

AggregateMetrics EvaluatePlans(const std::vector<ExecutablePlan>& plans,
                               const std::vector<LabelledWorld>& worlds, const Condition& goal,
                               const ExecutionOptions& options,
                               std::vector<ExecutionOutcome>* outcomes) {
  std::vector<ExecutionOutcome> all;
  for (const LabelledWorld& w : worlds) {
    ExecutionOptions o = options;
    o.key = w.name;
    all.push_back(ExecuteInWorld(plans, w.world, goal, o));
  }
  AggregateMetrics m = Aggregate(all, worlds);
  if (outcomes != nullptr) *outcomes = std::move(all);
  return m;
}

language::Condition TaskGoal(const world::Scenario& scenario) {
  const auto& variables = scenario.intention().goal_variables;
  std::string text;
  for (const auto& g : scenario.intention().goal) text += (text.empty() ? "" : " ^ ") + g;
  const Condition stated = language::ParseCondition(text, scenario.name() + ": intention.goal");
  std::vector<Conjunction> disjuncts;
  for (const Conjunction& d : stated.disjuncts()) {
    const auto placed = [&](const Term& object) {
      return std::any_of(d.begin(), d.end(), [&](const Literal& l) {
        return !l.negated && (l.atom.predicate == "in" || l.atom.predicate == "on") &&
               !l.atom.args.empty() && language::TermsMatch(l.atom.args[0], object);
      });
    };
    Conjunction task;
    for (Literal l : d) {
      if (!l.negated && l.atom.predicate == "position" && !l.atom.args.empty() &&
          placed(l.atom.args[0])) {
        continue;
      }
      for (Term& t : l.atom.args) {
        if (t.is_symbol() &&
            std::find(variables.begin(), variables.end(), t.name()) != variables.end()) {
          t = Term::Variable(t.name());
        }
      }
      task.push_back(std::move(l));
    }
    disjuncts.push_back(std::move(task));
  }
  return Condition::FromDisjuncts(std::move(disjuncts));
}

bool GoalHolds(const Condition& goal, const language::SymbolicState& state) {
  return !InjectiveBindings(goal, state).empty();
}

namespace {

bool Listed(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The first movable object in compartment `compartment` that is not listed in `ignore` and for
// which `counts` is true; nullptr when there is none.
const world::Object* Occupant(const world::World& world, const std::string& compartment,
                              const std::vector<std::string>& ignore,
                              const world::RelationOptions& options,
                              const std::function<bool(const world::Object&)>& counts) {
  for (const world::Object& x : world.objects()) {
    if (x.movable() && !Listed(ignore, x.name) && counts(x) &&
        world::IsIn(world, x.name, compartment, options)) {
      return &x;
    }
  }
  return nullptr;
}

// Generalized literals in(?o, ?c) [with type(?o, T)] of one disjunct: enough distinct objects of
// each type for the object variables, and enough compartments for the container variables that
// are empty or hold an object the goal could take as one of its variables (a cube already in a
// slot is part of a filled pallet). False with `why` set otherwise.
bool GeneralizedPlacementsFeasible(const world::World& world, const Conjunction& d,
                                   const std::vector<std::string>& movable_blockers,
                                   const world::RelationOptions& options, std::string* why) {
  std::map<std::string, std::string> type_of;  // object variable -> required type
  std::set<std::string> object_vars, container_vars;
  for (const Literal& l : d) {
    if (l.negated || l.atom.args.size() != 2 || !l.atom.args[0].is_variable()) continue;
    if (l.atom.predicate == "type" && l.atom.args[1].is_symbol()) {
      type_of[l.atom.args[0].name()] = l.atom.args[1].name();
    }
    if (l.atom.predicate == "in" && l.atom.args[1].is_variable()) {
      object_vars.insert(l.atom.args[0].name());
      container_vars.insert(l.atom.args[1].name());
    }
  }
  std::map<std::string, int> needed;  // type ("" any) -> distinct object variables
  for (const auto& v : object_vars) ++needed[type_of.count(v) ? type_of[v] : ""];
  for (const auto& [type, n] : needed) {
    const auto have = std::count_if(
        world.objects().begin(), world.objects().end(),
        [&](const world::Object& x) { return x.movable() && (type.empty() || x.type == type); });
    if (have < n) {
      *why = fmt::format("{} {} object(s) needed, {} present", n,
                         type.empty() ? std::string("movable") : type, have);
      return false;
    }
  }
  if (container_vars.empty()) return true;
  int free = 0;
  for (const world::CompartmentRef& c : world.Compartments()) {
    const auto blocks = [&](const world::Object& x) { return !needed.count(x.type); };
    if (Occupant(world, c.compartment->name, movable_blockers, options, blocks) == nullptr) ++free;
  }
  if (free < static_cast<int>(container_vars.size())) {
    *why = fmt::format("{} free compartment(s) needed, {} available", container_vars.size(), free);
    return false;
  }
  return true;
}

}  // namespace

bool GoalFeasible(const world::World& world, const Condition& goal,
                  const std::vector<std::string>& movable_blockers,
                  const world::RelationOptions& options, std::string* reason) {
  std::string why;
  for (const Conjunction& d : goal.disjuncts()) {
    bool ok = GeneralizedPlacementsFeasible(world, d, movable_blockers, options, &why);
    for (const Literal& l : d) {
      if (!ok) break;
      if (l.negated || l.atom.args.size() != 2 || l.atom.args[0].is_variable()) continue;
      const std::string o = l.atom.args[0].name();
      const Term& t = l.atom.args[1];
      const world::Object* obj = world.FindObject(o);
      if (obj == nullptr) {
        if (world.FindCompartment(o)) continue;  // type(shelf9, shelf)
        ok = false;
        why = fmt::format("no object {}", o);
        break;
      }
      std::vector<std::string> ignore = movable_blockers;
      ignore.push_back(o);
      if (l.atom.predicate == "in" && t.is_symbol()) {
        if (!world.FindCompartment(t.name())) {
          ok = false;
          why = fmt::format("no compartment {}", t.name());
          break;
        }
        const auto any = [](const world::Object&) { return true; };
        if (const world::Object* x = Occupant(world, t.name(), ignore, options, any)) {
          ok = false;
          why = fmt::format("{} is blocked by {}", t.name(), x->name);
        }
      } else if (l.atom.predicate == "position" && t.kind() == Term::Kind::kPosition) {
        if (!world::HasSpace(world, obj->type, t.position(), options, ignore)) {
          ok = false;
          why = fmt::format("{} mm is not free for {}", world::FormatPositionMm(t.position()), o);
        }
      } else if (l.atom.predicate == "type" && t.is_symbol() && obj->type != t.name()) {
        ok = false;
        why = fmt::format("{} is a {}, not a {}", o, obj->type, t.name());
      }
    }
    if (ok) return true;
  }
  if (reason != nullptr) *reason = why;
  return false;
}

}  // namespace rpd::execution
