#include "framework/execution/plan_check.h"

#include <algorithm>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "framework/execution/backend.h"
#include "framework/execution/executor.h"
#include "framework/execution/instantiation.h"
#include "framework/execution/scoring.h"
#include "framework/execution/sequencing.h"
#include "framework/induction/knowledge_base.h"
#include "framework/language/text_format.h"
#include "framework/language/world_state.h"
#include "framework/world/manipulation.h"
#include "framework/world/scenario.h"

namespace rpd::execution {
namespace {

using induction::GroupRole;
using induction::GroupTrace;
using induction::InducedLoop;
using induction::InducedPlan;
using language::Binding;
using language::Condition;
using language::Operator;
using language::Term;

// the stored form's plan name; its group plans NAME_OGk are renamed back to OGk so that the
// check's messages name the groups as the induction does
constexpr const char* kStoredName = "check";

void StripPrefix(std::vector<Operator>* body, const std::string& prefix) {
  for (Operator& op : *body) {
    if (op.kind == Operator::Kind::kCall && op.name.rfind(prefix, 0) == 0) {
      op.name = op.name.substr(prefix.size());
    }
    StripPrefix(&op.body, prefix);
    StripPrefix(&op.else_body, prefix);
  }
}

// the induced plan as execution runs it (objects turned into variables named after them)
ExecutablePlan StoredForm(const InducedPlan& plan, const world::World& initial) {
  induction::StoredPlan stored = induction::MakeStoredPlan(plan, initial, kStoredName);
  const std::string prefix = std::string(kStoredName) + "_";
  for (size_t i = 0; i < stored.file.plans.size(); ++i) {
    Operator& p = stored.file.plans[i];
    if (i > 0 && p.name.rfind(prefix, 0) == 0) p.name = p.name.substr(prefix.size());
    StripPrefix(&p.body, prefix);
    StripPrefix(&p.else_body, prefix);
  }
  for (auto& g : stored.entry.groups) {
    if (g.plan.rfind(prefix, 0) == 0) g.plan = g.plan.substr(prefix.size());
  }
  return FromStored(stored);
}

const InducedLoop* LoopWithBody(const InducedPlan& plan, const std::string& body) {
  for (const auto& l : plan.loops) {
    if (l.body_plan == body) return &l;
  }
  return nullptr;
}

// the demonstration's binding: every variable the dialog introduced bound to the constant it
// replaced (an object, a type, a place), and every parameter naming a movable object of the
// demonstration's world (the stored form's ?cyl1) bound to that object. A loop body's variables
// are not among them: the body's object and place bind per iteration.
Binding DemonstrationBinding(const InducedPlan& plan, const ExecutablePlan& stored,
                             const world::World& initial) {
  Binding b;
  for (const auto& [constant, variable] : plan.variables) {
    const Condition c = language::ParseCondition(fmt::format("c({})", constant), "constant");
    b[variable] = c.disjuncts().at(0).at(0).atom.args.at(0);
  }
  for (const std::string& p : stored.main().params) {
    const world::Object* o = initial.FindObject(p);
    if (o != nullptr && o->movable()) b.emplace(p, Term::Symbol(p));
  }
  return b;
}

// a loop body's selection: its grip's condition, else its precondition without space and
// position literals
Condition BodySelection(const Operator& body) {
  for (const auto& op : body.body) {
    if (op.kind == Operator::Kind::kBasic && op.basic.kind == trace::BoKind::kGrip &&
        !op.basic.selection.is_true()) {
      return op.basic.selection;
    }
  }
  return language::DropLiterals(body.pre, [](const language::Literal& l) {
    return l.atom.predicate == "space" || l.atom.predicate == "position";
  });
}

// The instantiator of the check (see plan_check.h): groups and demonstrated loop iterations take
// the demonstration's objects and places; further loop iterations the patterns the demonstration
// shows; every other choice the first binding.
class DemonstrationInstantiator final : public internal::Instantiator {
 public:
  DemonstrationInstantiator(const InducedPlan& plan, const world::RelationOptions& relations,
                            PlanCheck* out)
      : plan_(plan), relations_(relations), out_(out) {}

  std::size_t Choose(const std::vector<Binding>&) override { return 0; }

  bool BindGroup(const internal::GroupVisit& visit, const world::World& w, Binding* gb,
                 std::string* reason) override {
    current_ = Current{};
    current_.loop = LoopWithBody(plan_, visit.group.name);
    if (current_.loop == nullptr) {
      for (size_t k = 0; k < plan_.forward.groups.size(); ++k) {
        if (plan_.forward.groups[k].name == visit.group.name) current_.group = static_cast<int>(k);
      }
      if (current_.group < 0) {
        *reason = "a group the induction did not make: " + visit.group.name;
        return false;
      }
      (*gb)[visit.data.object] = Term::Symbol(plan_.forward.groups[current_.group].object);
      return true;
    }
    // the n-th run of a loop body is the loop's n-th iteration (in the plan, and in the replay
    // of the demonstrated groups)
    const int n = visits_[visit.group.name]++;
    current_.iteration = n;
    if (n < static_cast<int>(current_.loop->groups.size())) {
      current_.group = current_.loop->groups[n];
      (*gb)[visit.data.object] = Term::Symbol(plan_.forward.groups[current_.group].object);
      return true;
    }
    // beyond the demonstration: the object the loop condition bound, else the body's selection
    if (!gb->count(visit.data.object)) {
      const Condition selection = BodySelection(visit.group);
      const auto bindings =
          language::Unify(language::Substitute(selection, *gb), language::StateOf(w, relations_));
      if (!bindings.empty()) {
        const auto it = bindings.front().find(visit.data.object);
        if (it != bindings.front().end() && it->second.is_symbol()) {
          (*gb)[visit.data.object] = it->second;
        }
      }
      if (!gb->count(visit.data.object)) {
        *reason = fmt::format(
            "{} still holds after {} iterations, but no object satisfies {}'s "
            "selection {}",
            LoopText(visit), visit.iteration, visit.group.name,
            language::FormatCondition(selection));
        return false;
      }
    }
    return true;
  }

  std::optional<Eigen::Vector3d> Place(const internal::GroupVisit& visit, const world::World& w,
                                       const Binding& gb, std::string* reason) override {
    const std::string object = gb.at(visit.data.object).name();
    std::optional<Eigen::Vector3d> place;
    if (current_.group >= 0) {
      place = plan_.forward.groups[current_.group].X_WO_end.position;
      out_->executed_groups.push_back(current_.group);
    } else {
      place = NextPlace(w, *current_.loop, object, last_placed_[current_.loop]);
      if (!place) {
        *reason = fmt::format(
            "{} still holds after {} iterations, but the demonstration shows no further place "
            "for {}",
            LoopText(visit), visit.iteration, object);
        return std::nullopt;
      }
      out_->executed_groups.push_back(current_.loop->groups.front());
      ++out_->loop_iterations_beyond_demonstration;
    }
    if (current_.loop != nullptr) last_placed_[current_.loop] = object;
    return place;
  }

 private:
  struct Current {
    const InducedLoop* loop = nullptr;
    int group = -1;  // the demonstrated group run now (-1: an iteration beyond them)
    int iteration = -1;
  };

  static std::string LoopText(const internal::GroupVisit& visit) {
    const bool is_while = visit.loop == nullptr || visit.loop->kind == Operator::Kind::kWhile;
    return fmt::format("{} {}", is_while ? "while" : "until not",
                       visit.loop ? language::FormatCondition(visit.loop->condition) : "");
  }

  // where an iteration beyond the demonstrated ones puts its object: the next free compartment
  // of the demonstrated targets' container and type (a pallet's slots), or on the object the
  // previous iteration placed (a tower); nullopt when the demonstration shows neither pattern
  std::optional<Eigen::Vector3d> NextPlace(const world::World& w, const InducedLoop& loop,
                                           const std::string& object,
                                           const std::string& last_placed) const {
    const auto& groups = plan_.forward.groups;
    const auto first = w.FindCompartment(groups[loop.groups.front()].support_end);
    bool compartments = first.has_value();
    bool tower = true;
    for (size_t i = 0; i < loop.groups.size(); ++i) {
      const GroupTrace& g = groups[loop.groups[i]];
      const auto c = w.FindCompartment(g.support_end);
      if (!c || !first || c->container != first->container ||
          c->compartment->type != first->compartment->type) {
        compartments = false;
      }
      const int previous = loop.groups[i] - 1;
      if (previous < 0 || g.support_end != groups[previous].object) tower = false;
    }
    if (compartments) {
      const world::Object& o = w.GetObject(object);
      for (const auto& c : w.Compartments()) {
        if (c.container != first->container || c.compartment->type != first->compartment->type) {
          continue;
        }
        bool occupied = false;
        for (const auto& other : w.objects()) {
          if (other.name != object && other.movable() &&
              world::IsIn(w, other.name, c.compartment->name, relations_)) {
            occupied = true;
          }
        }
        if (occupied) continue;
        world::ManipulationConfig m;
        m.object = object;
        m.to_place = c.compartment->name;
        const world::Pose target = world::ManipulationTarget(w, m);
        if (world::HasSpace(w, o.type, target.position, relations_)) return target.position;
      }
      return std::nullopt;
    }
    if (tower && !last_placed.empty()) {
      const world::Object& top = w.GetObject(last_placed);
      Eigen::Vector3d target = top.X_WO.position;
      target.z() = top.TopZ();
      return target;
    }
    return std::nullopt;
  }

  const InducedPlan& plan_;
  const world::RelationOptions& relations_;
  PlanCheck* out_;
  Current current_;
  std::map<std::string, int> visits_;  // runs of each loop body so far
  std::map<const InducedLoop*, std::string> last_placed_;
};

struct Run {
  bool completed = false;  // no abort, no dropped object, no missed grip
  std::string reason;
  bool intention_reached = false;
  int loop_iterations = 0;
  world::World final_world;
};

// `body` (steps of the stored plan's file) under `binding` from `initial`, on the symbolic backend
Run RunOnWorldModel(const ExecutablePlan& stored, const std::vector<Operator>& body,
                    Binding binding, const world::World& initial, const Condition& intention,
                    const ExecutionOptions& options, internal::Instantiator* instantiator) {
  internal::SymbolicBackend backend(options, /*check_ik=*/false);
  internal::Executor ex(initial, options, &backend);
  internal::Sequencer seq(stored, options, &ex, instantiator);
  if (ex.Start()) seq.RunBody(body, &binding);
  Run r;
  if (ex.aborted()) {
    r.reason = ex.reason();
  } else if (ex.dropped()) {
    r.reason = *ex.dropped();
  } else if (ex.missed()) {
    r.reason = *ex.missed();
  } else {
    r.completed = true;
  }
  r.loop_iterations = seq.out().loop_iterations;
  r.final_world = ex.world();
  r.intention_reached = GoalHolds(intention, language::StateOf(r.final_world, options.relations));
  return r;
}

const Operator* FindCall(const std::vector<Operator>& body, const std::string& name) {
  for (const Operator& op : body) {
    if (op.kind == Operator::Kind::kCall && op.name == name) return &op;
    if (const Operator* in = FindCall(op.body, name)) return in;
    if (const Operator* in = FindCall(op.else_body, name)) return in;
  }
  return nullptr;
}

void CollectPositions(const Condition& c, std::vector<Eigen::Vector3d>* out) {
  for (const auto& d : c.disjuncts()) {
    for (const auto& l : d) {
      for (const auto& t : l.atom.args) {
        if (t.kind() == Term::Kind::kPosition) out->push_back(t.position());
      }
    }
  }
}

void CollectPositions(const std::vector<Operator>& body, std::vector<Eigen::Vector3d>* out) {
  for (const auto& op : body) {
    CollectPositions(op.pre, out);
    CollectPositions(op.post, out);
    CollectPositions(op.condition, out);
    CollectPositions(op.body, out);
    CollectPositions(op.else_body, out);
  }
}

}  // namespace

PlanCheck CheckPlan(const InducedPlan& plan, const world::World& initial,
                    const world::RelationOptions& relation_options) {
  PlanCheckOptions o;
  o.relations = relation_options;
  return CheckPlan(plan, initial, o);
}

PlanCheck CheckPlan(const InducedPlan& plan, const world::World& initial,
                    const PlanCheckOptions& check_options) {
  PlanCheck out;
  ExecutionOptions options;
  options.instantiation = InstantiationPolicy::kFirst;
  options.max_loop_iterations = check_options.max_loop_iterations;
  // space atoms with a variable type are enumerated from the stored atoms: report them for
  // every place the plan mentions
  options.relations = check_options.relations;
  for (const auto& p : plan.plans.plans) {
    CollectPositions(p.pre, &options.relations.extra_places);
    CollectPositions(p.post, &options.relations.extra_places);
    CollectPositions(p.body, &options.relations.extra_places);
  }
  const ExecutablePlan stored = StoredForm(plan, initial);
  const Condition intention = Condition::FromConjunction(plan.intention);

  // the precondition under the demonstration's binding, then the plan's body
  Binding binding = DemonstrationBinding(plan, stored, initial);
  const std::vector<Binding> instantiations =
      Instantiations(stored.main().pre, binding, language::StateOf(initial, options.relations),
                     options.max_bindings);
  out.precondition_holds = !instantiations.empty();
  if (out.precondition_holds) {
    binding = instantiations.front();
  } else {
    out.reason = "the plan's precondition does not hold initially";
  }
  DemonstrationInstantiator instantiator(plan, options.relations, &out);
  const Run run = RunOnWorldModel(stored, stored.main().body, binding, initial, intention, options,
                                  &instantiator);
  out.loop_iterations = run.loop_iterations;
  out.intention_reached = run.intention_reached;
  out.final_world = run.final_world;
  if (out.reason.empty() && !run.completed) out.reason = run.reason;
  if (out.reason.empty() && !out.intention_reached) {
    out.reason = "the intention does not hold at the end";
  }
  out.ok = out.precondition_holds && run.completed && out.intention_reached;

  // the demonstration without its dropped groups: every kept group in order, with its
  // precondition checked when it starts, whatever the plan's branch conditions say
  std::vector<Operator> kept;
  for (size_t k = 0; k < plan.forward.groups.size(); ++k) {
    if (plan.roles[k] == GroupRole::kSuperfluous) continue;
    std::string name = plan.forward.groups[k].name;
    for (const auto& l : plan.loops) {
      if (std::find(l.groups.begin(), l.groups.end(), static_cast<int>(k)) != l.groups.end()) {
        name = l.body_plan;
      }
    }
    const Operator* call = FindCall(stored.main().body, name);
    kept.push_back(call != nullptr ? *call : Operator::Call(name, {}));
  }
  PlanCheck replay_record;
  DemonstrationInstantiator replay_instantiator(plan, options.relations, &replay_record);
  const Run replay =
      RunOnWorldModel(stored, kept, binding, initial, intention, options, &replay_instantiator);
  out.reached_without_dropped = replay.completed && replay.intention_reached;
  if (!replay.completed) {
    out.without_dropped_reason = replay.reason;
  } else if (!replay.intention_reached) {
    out.without_dropped_reason = "the intention does not hold at the end";
  }
  if (!out.reached_without_dropped && out.reason.empty()) {
    out.reason = "without the dropped groups: " + out.without_dropped_reason;
  }
  out.ok = out.ok && out.reached_without_dropped;
  return out;
}

}  // namespace rpd::execution
