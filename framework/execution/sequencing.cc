#include "framework/execution/sequencing.h"

#include <chrono>
#include <optional>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/execution/scoring.h"
#include "framework/execution/valii_run_internal.h"
#include "framework/language/text_format.h"
#include "framework/language/translator.h"
#include "framework/language/world_state.h"
#include "framework/robot/inverse_kinematics.h"
#include "framework/world/relations.h"

namespace rpd::execution::internal {

using language::BasicOperation;
using language::Binding;
using language::Condition;
using language::Conjunction;
using language::Literal;
using language::Operator;
using language::Term;
using trace::BoKind;

namespace {

Term Substitute(const Term& t, const Binding& b) {
  if (!t.is_variable()) return t;
  auto it = b.find(t.name());
  return it == b.end() ? t : it->second;
}

// The tool yaw of a demonstrated frame (no orientation: the demonstration's yaw was 0).
double DemoToolYaw(const language::Frame& f) {
  return f.q_WT ? world::YawOf(world::Pose(f.p_WT, f.q_WT->normalized())) : 0.0;
}

// The frame orientation of the tool pointing down at `yaw`; none (the translator's and the
// executor's default, language::ToolDownOrientation, yaw pi) when it is the default.
std::optional<Eigen::Quaterniond> ToolOrientation(double yaw) {
  const Eigen::Quaterniond q = world::Pose::ToolDown(Eigen::Vector3d::Zero(), yaw).rotation;
  if (q.angularDistance(language::ToolDownOrientation()) <= 1e-9) return std::nullopt;
  return q;
}

// `p` turned by `turn` about the vertical through `centre`.
Eigen::Vector3d TurnAbout(const Eigen::Vector3d& p, const Eigen::Vector3d& centre, double turn) {
  return centre + Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * (p - centre);
}

}  // namespace

language::SymbolicState Sequencer::State() const {
  return language::StateOf(ex_->world(), o_.relations);
}

std::vector<Binding> Sequencer::Bindings(const Condition& c) const {
  language::UnifyOptions uo;
  uo.max_bindings = o_.max_bindings;
  return language::Unify(c, language::StateOf(ex_->world(), o_.relations), uo);
}

bool Sequencer::Run(const Binding& binding) {
  Binding b = binding;
  return RunBody(plan_.main().body, &b);
}

bool Sequencer::RunBody(const std::vector<Operator>& body, Binding* b) {
  for (const Operator& op : body) {
    if (!RunOp(op, b, nullptr, nullptr)) return false;
  }
  return true;
}

bool Sequencer::RunOp(const Operator& op, Binding* b, const Condition* loop,
                      const Binding* loop_binding) {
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
        MergeBinding(bs[inst_->Choose(bs)], b);
        return RunBody(op.body, b);
      }
      ++out_.branches_skipped;
      return RunBody(op.else_body, b);
    }
    case Operator::Kind::kWhile:
    case Operator::Kind::kRepeat:
      return RunLoop(op, b);
  }
  return true;
}

// a while loop checks its condition before each iteration, a repeat loop after each; each
// iteration runs the body on a copy of the enclosing binding
bool Sequencer::RunLoop(const Operator& op, Binding* b) {
  const bool is_while = op.kind == Operator::Kind::kWhile;
  for (int it = 0;; ++it) {
    const Condition c = language::Substitute(op.condition, *b);
    std::vector<Binding> bs;
    if (is_while) {
      bs = Bindings(c);
      if (bs.empty()) break;
    }
    if (it >= o_.max_loop_iterations) {
      return ex_->Abort(OutcomeClass::kGoalNotReached,
                        fmt::format("{} {}: the loop did not end within {} iterations",
                                    is_while ? "while" : "repeat until",
                                    language::FormatCondition(op.condition), it));
    }
    Binding lb;
    if (is_while) lb = bs[inst_->Choose(bs)];
    ++out_.loop_iterations;
    Binding iteration = *b;
    loops_.push_back({&op, it});
    for (const Operator& step : op.body) {
      if (!RunOp(step, &iteration, &op.condition, is_while ? &lb : nullptr)) {
        loops_.pop_back();
        return false;
      }
    }
    loops_.pop_back();
    if (!is_while && !Bindings(c).empty()) break;
  }
  return true;
}

const ExecutablePlan* Sequencer::FindMacro(const std::string& name) const {
  if (o_.macros == nullptr) return nullptr;
  for (const ExecutablePlan& p : *o_.macros) {
    if (!p.file.plans.empty() && p.main().name == name) return &p;
  }
  return nullptr;
}

// A stored plan called as a macro: its parameters from the call's arguments, its precondition
// unified with the world as it is now (one binding chosen as for a branch), then its body run
// with its own group data (the knowledge-base entry) on the same executor.
bool Sequencer::RunMacro(const ExecutablePlan& macro, const Operator& call, const Binding& b) {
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
  MergeBinding(bs[inst_->Choose(bs)], &mb);
  Sequencer inner(macro, o_, ex_, inst_);
  inner.depth_ = depth_ + 1;
  const bool ok = inner.Run(mb);
  const SequencedProgram& in = inner.out();
  out_.groups.insert(out_.groups.end(), in.groups.begin(), in.groups.end());
  out_.branches_taken += in.branches_taken;
  out_.branches_skipped += in.branches_skipped;
  out_.loop_iterations += in.loop_iterations;
  return ok;
}

bool Sequencer::RunCall(const Operator& call, const Binding& b, const Condition* loop,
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
    for (const auto& [lv, gv] : MapLoopVariables(*loop, *group)) {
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

bool Sequencer::RunGroup(const Operator& group, const induction::KnowledgeGroup& kg, Binding* gb) {
  const GroupVisit visit{group, kg, loops_.empty() ? nullptr : loops_.back().loop,
                         loops_.empty() ? -1 : loops_.back().iteration};
  std::string why;
  if (!inst_->BindGroup(visit, ex_->world(), gb, &why)) {
    return ex_->Abort(OutcomeClass::kGoalNotReached, why);
  }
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
    MergeBinding(bs[inst_->Choose(bs)], gb);
  }
  const Term object = Term::Symbol(GroupObject(kg, *gb));
  const world::Object* obj = ex_->world().FindObject(object.name());
  if (obj == nullptr) {
    return ex_->Abort(OutcomeClass::kGoalNotReached,
                      fmt::format("{}: no object {} in the world", group.name, object.name()));
  }
  const Eigen::Vector3d pick = obj->X_WO.position;
  const std::optional<Eigen::Vector3d> target = inst_->Place(visit, ex_->world(), *gb, &why);
  if (!target) return ex_->Abort(OutcomeClass::kGoalNotReached, why);
  const Eigen::Vector3d place = *target;
  // bind a variable target position (position(?o,?p)) to the place
  const Condition post = language::Substitute(group.post, *gb);
  for (const Conjunction& d : post.disjuncts()) {
    for (const Literal& l : d) {
      if (!l.negated && l.atom.predicate == "position" && l.atom.args.size() == 2 &&
          l.atom.args[1].is_variable() && !l.atom.args[0].is_variable() &&
          l.atom.args[0].name() == object.name()) {
        gb->emplace(l.atom.args[1].name(), Term::Position(place));
      }
    }
  }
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
  // the tool's yaw at the grip and the release (instantiation.h, ChooseGroupYaws): a turned part
  // is gripped as demonstrated relative to it and placed with the demonstrated yaw
  DemoYaws demo;
  demo.part_pick = kg.pick_yaw;
  demo.part_place = kg.place_yaw;
  int ungrip = -1;
  for (size_t k = 0; k < body.size(); ++k) {
    if (body[k].kind != Operator::Kind::kBasic) continue;
    const BasicOperation& b = body[k].basic;
    if (b.is_motion() && b.destination.kind() == Term::Kind::kFrame) {
      if (grip < 0 || int(k) < grip) demo.tool_grip = DemoToolYaw(b.destination.frame());
      if (ungrip < 0) demo.tool_release = DemoToolYaw(b.destination.frame());
    }
    if (grip >= 0 && int(k) > grip && b.kind == BoKind::kUngrip && ungrip < 0) {
      ungrip = static_cast<int>(k);
    }
  }
  // the approaches' targets (the grip and the release points, never lowered) must have an IK
  // solution with the tool turned to the yaw (the wrist's limits)
  const auto reachable = [&](bool place_phase, double yaw) {
    if (o_.robot == nullptr) return true;
    bool after_grip_transfer = false;
    for (size_t k = 0; k < body.size(); ++k) {
      if (body[k].kind != Operator::Kind::kBasic) continue;
      const BasicOperation& b = body[k].basic;
      if (grip >= 0 && int(k) > grip && b.kind == BoKind::kTransfer) after_grip_transfer = true;
      if (after_grip_transfer != place_phase || b.kind != BoKind::kApproach ||
          b.destination.kind() != Term::Kind::kFrame) {
        continue;
      }
      const Eigen::Vector3d p = b.destination.position() - (place_phase ? kg.place : pick_demo) +
                                (place_phase ? place : pick);
      const world::Pose X_WT = world::Pose::ToolDown(p, yaw);
      if (!robot::SolveIk(*o_.robot, IsometryOf(X_WT), o_.robot->home).ok()) return false;
    }
    return true;
  };
  const GroupYaws yaws = ChooseGroupYaws(
      *obj, demo, world::YawOf(ex_->world().manipulator().X_WT),
      [&](double yaw) { return reachable(false, yaw); },
      [&](double yaw) { return reachable(true, yaw); });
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
      // moved with the object (the pick) or with the target place, the demonstrated grasp turned
      // about the part's vertical axis with the tool
      language::Frame f = bo.destination.frame();
      f.p_WT = place_phase ? TurnAbout(f.p_WT - kg.place + place, place, yaws.place_turn)
                           : TurnAbout(f.p_WT - pick_demo + pick, pick, yaws.pick_turn);
      f.q_WT = ToolOrientation(place_phase ? yaws.release : yaws.grip);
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

ExecutionOutcome RunInstantiated(const ExecutablePlan& plan, const Binding& binding,
                                 const world::World& world, const Condition& goal,
                                 const ExecutionOptions& o, bool dry_run) {
  const auto t0 = std::chrono::steady_clock::now();
  core::RandomGenerator rng = core::DeriveStream(o.seed, o.key, "sequencing");
  PolicyInstantiator instantiator(o, &rng);
  if (o.simulate && !dry_run) {
    // simulated: sequence on the world model (no IK: the robot's own IK decides), then run the
    // emitted VAL II program on the Simbody PUMA (valii_run_internal.h)
    if (o.robot == nullptr) {
      throw ConfigError("execution: simulate is set but no robot model is given");
    }
    ExecutionOptions planning_options = o;
    planning_options.simulate = false;
    SymbolicBackend planning(planning_options, /*check_ik=*/false);
    Executor ex(world, planning_options, &planning);
    Sequencer seq(plan, planning_options, &ex, &instantiator);
    if (ex.Start()) seq.Run(binding);
    std::optional<PlanningAbort> stopped;
    if (ex.aborted()) stopped = PlanningAbort{*ex.aborted(), ex.reason()};
    ExecutionOutcome out = RunTranslated(ex.program(), seq.out(), stopped, world, goal, o);
    out.plan = plan.main().name;
    out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }
  auto backend = MakeBackend(o, dry_run);
  Executor ex(world, o, backend.get());
  Sequencer seq(plan, o, &ex, &instantiator);
  if (ex.Start()) seq.Run(binding);
  ExecutionOutcome out = Finish(ex, std::move(seq.out()), world, goal, o, t0);
  out.plan = plan.main().name;
  return out;
}

}  // namespace rpd::execution::internal
