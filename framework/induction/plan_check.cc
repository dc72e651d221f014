#include "framework/induction/plan_check.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/language/text_format.h"
#include "framework/world/manipulation.h"
#include "framework/world/scenario.h"

namespace rpd::induction {

language::SymbolicState StateOf(const world::World& world, const world::RelationOptions& options) {
  language::SymbolicState state(world::ExtractRelations(world, options));
  state.SetEvaluator("space", [&world, options](const language::Atom& a) {
    if (a.args.size() != 2 || !a.args[0].is_symbol() ||
        a.args[1].kind() != language::Term::Kind::kPosition) {
      return false;
    }
    if (!world.TypeShape(a.args[0].name())) return false;
    return world::HasSpace(world, a.args[0].name(), a.args[1].position(), options);
  });
  return state;
}

namespace {

std::vector<language::Literal> AllLiterals(const language::Condition& c) {
  std::vector<language::Literal> out;
  for (const auto& d : c.disjuncts()) out.insert(out.end(), d.begin(), d.end());
  return out;
}

struct Walker {
  const InducedPlan& plan;
  const world::RelationOptions& options;
  world::World w;
  PlanCheck* out;
  int max_loop_iterations = 100;

  int GroupIndex(const std::string& name) const {
    for (size_t k = 0; k < plan.forward.groups.size(); ++k) {
      if (plan.forward.groups[k].name == name) return static_cast<int>(k);
    }
    return -1;
  }
  const language::Operator* GroupPlan(const std::string& name) const {
    return plan.plans.Find(name);
  }
  bool Holds(const language::Condition& c) const {
    const world::World snapshot = w;
    return language::Holds(c, StateOf(snapshot, options));
  }
  bool Fail(std::string reason) {
    if (out->reason.empty()) out->reason = std::move(reason);
    return false;
  }
  bool RunGroup(int k, const language::Operator& group_plan) {
    if (!Holds(group_plan.pre)) {
      return Fail(fmt::format("{}: precondition {} does not hold", plan.forward.groups[k].name,
                              language::FormatCondition(group_plan.pre)));
    }
    const GroupTrace& g = plan.forward.groups[k];
    const auto r = world::PickAndPlace(w, g.object, g.X_WO_end);
    if (!r.ok) return Fail(fmt::format("{}: {}", g.name, r.reason));
    out->executed_groups.push_back(k);
    return true;
  }
  // the body's object variable and its selection (the grip's condition, else the body's
  // precondition)
  std::optional<language::Term> BodyObject(const language::Operator& body) const {
    for (const auto& op : body.body) {
      if (op.kind == language::Operator::Kind::kBasic && op.basic.object) return op.basic.object;
    }
    return std::nullopt;
  }
  language::Condition BodySelection(const language::Operator& body) const {
    for (const auto& op : body.body) {
      if (op.kind == language::Operator::Kind::kBasic && op.basic.kind == trace::BoKind::kGrip &&
          !op.basic.selection.is_true()) {
        return op.basic.selection;
      }
    }
    return language::DropLiterals(body.pre, [](const language::Literal& l) {
      return l.atom.predicate == "space" || l.atom.predicate == "position";
    });
  }
  // where an iteration beyond the demonstrated ones puts its object: the next free compartment
  // of the demonstrated targets' container and type (a pallet's slots), or on the object the
  // previous iteration placed (a tower); nullopt when the demonstration shows neither pattern
  std::optional<world::Pose> NextPlace(const InducedLoop& loop, const std::string& object,
                                       const std::string& last_placed) const {
    const auto& groups = plan.forward.groups;
    const auto first = w.FindCompartment(groups[loop.groups.front()].support_end);
    bool compartments = first.has_value();
    bool tower = loop.groups.size() >= 1;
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
              world::IsIn(w, other.name, c.compartment->name, options)) {
            occupied = true;
          }
        }
        if (occupied) continue;
        world::ManipulationConfig m;
        m.object = object;
        m.to_place = c.compartment->name;
        const world::Pose target = world::ManipulationTarget(w, m);
        if (world::HasSpace(w, o.type, target.position, options)) return target;
      }
      return std::nullopt;
    }
    if (tower && !last_placed.empty()) {
      const world::Object& top = w.GetObject(last_placed);
      world::Pose target = top.X_WO;
      target.position.z() = top.TopZ();
      return target;
    }
    return std::nullopt;
  }
  // runs a loop until its condition says it ends (while: false before an iteration; repeat: true
  // after one), at most max_loop_iterations times: the demonstrated iterations first, then
  // further ones on an object the body's selection binds
  bool RunLoop(const language::Operator& op, const InducedLoop& loop) {
    const auto* gp = GroupPlan(loop.body_plan);
    if (!gp) return Fail("unknown loop body " + loop.body_plan);
    const bool is_while = op.kind == language::Operator::Kind::kWhile;
    const std::string cond = language::FormatCondition(op.condition);
    std::string last_placed;
    for (int it = 0;; ++it) {
      if (is_while && !Holds(op.condition)) break;
      if (it >= max_loop_iterations) {
        return Fail(fmt::format("{} {}: the loop did not end within {} iterations",
                                is_while ? "while" : "repeat until", cond, max_loop_iterations));
      }
      if (it < static_cast<int>(loop.groups.size())) {
        const int k = loop.groups[it];
        if (!RunGroup(k, *gp)) return false;
        last_placed = plan.forward.groups[k].object;
      } else {
        const auto var = BodyObject(*gp);
        if (!var || !var->is_variable()) {
          return Fail(
              fmt::format("{}: iteration {} has no object variable", loop.body_plan, it + 1));
        }
        const world::World snapshot = w;
        const language::SymbolicState state = StateOf(snapshot, options);
        // the object: bound by the while condition (its variable mapped onto the body's by a
        // shared literal, as execution does), else by the body's selection
        std::string object;
        if (is_while) {
          const auto map = MapLoopVariables(op.condition, *gp);
          for (const auto& b : language::Unify(op.condition, state)) {
            for (const auto& [lv, bv] : map) {
              const auto t = b.find(lv);
              if (bv == var->name() && t != b.end() && t->second.is_symbol() && object.empty()) {
                object = t->second.name();
              }
            }
          }
        }
        if (object.empty()) {
          const auto bindings = language::Unify(BodySelection(*gp), state);
          if (!bindings.empty()) {
            const auto t = bindings.front().find(var->name());
            if (t != bindings.front().end() && t->second.is_symbol()) object = t->second.name();
          }
        }
        if (object.empty()) {
          return Fail(
              fmt::format("{} {} still holds after {} iterations, but no object satisfies "
                          "{}'s selection {}",
                          is_while ? "while" : "until not", cond, it, loop.body_plan,
                          language::FormatCondition(BodySelection(*gp))));
        }
        const auto place = NextPlace(loop, object, last_placed);
        if (!place) {
          return Fail(
              fmt::format("{} {} still holds after {} iterations, but the demonstration "
                          "shows no further place for {}",
                          is_while ? "while" : "until not", cond, it, object));
        }
        const auto r = world::PickAndPlace(w, object, *place);
        if (!r.ok)
          return Fail(fmt::format("{} iteration {}: {}", loop.body_plan, it + 1, r.reason));
        out->executed_groups.push_back(loop.groups.front());
        ++out->loop_iterations_beyond_demonstration;
        last_placed = object;
      }
      ++out->loop_iterations;
      if (!is_while && Holds(op.condition)) break;
    }
    return true;
  }
  bool Run(const std::vector<language::Operator>& body) {
    for (const auto& op : body) {
      switch (op.kind) {
        case language::Operator::Kind::kCall: {
          const int k = GroupIndex(op.name);
          const auto* gp = GroupPlan(op.name);
          if (k < 0 || !gp) return Fail("unknown group plan " + op.name);
          if (!RunGroup(k, *gp)) return false;
          break;
        }
        case language::Operator::Kind::kIf:
          if (Holds(op.condition)) {
            if (!Run(op.body)) return false;
          } else if (!Run(op.else_body)) {
            return false;
          }
          break;
        case language::Operator::Kind::kWhile:
        case language::Operator::Kind::kRepeat: {
          const InducedLoop* loop = nullptr;
          for (const auto& l : plan.loops) {
            if (!op.body.empty() && l.body_plan == op.body[0].name) loop = &l;
          }
          if (!loop) return Fail("a loop the induction did not make");
          if (!RunLoop(op, *loop)) return false;
          break;
        }
        default:
          return Fail("unexpected step " + language::FormatStep(op));
      }
    }
    return true;
  }
};

}  // namespace

namespace {
void CollectPositions(const language::Condition& c, std::vector<Eigen::Vector3d>* out) {
  for (const auto& d : c.disjuncts()) {
    for (const auto& l : d) {
      for (const auto& t : l.atom.args) {
        if (t.kind() == language::Term::Kind::kPosition) out->push_back(t.position());
      }
    }
  }
}
void CollectPositions(const std::vector<language::Operator>& body,
                      std::vector<Eigen::Vector3d>* out) {
  for (const auto& op : body) {
    CollectPositions(op.pre, out);
    CollectPositions(op.post, out);
    CollectPositions(op.condition, out);
    CollectPositions(op.body, out);
    CollectPositions(op.else_body, out);
  }
}
}  // namespace

std::map<std::string, std::string> MapLoopVariables(const language::Condition& loop,
                                                    const language::Operator& body) {
  std::vector<language::Literal> loop_lits = AllLiterals(loop);
  std::stable_partition(loop_lits.begin(), loop_lits.end(),
                        [](const language::Literal& l) { return !l.negated; });
  std::vector<language::Literal> body_lits = AllLiterals(body.pre);
  for (const auto& l : AllLiterals(body.post)) body_lits.push_back(l);
  std::map<std::string, std::string> map;
  std::set<std::string> used;
  for (const auto& l : loop_lits) {
    for (const auto& g : body_lits) {
      if (g.atom.predicate != l.atom.predicate || g.atom.args.size() != l.atom.args.size()) {
        continue;
      }
      bool compatible = true;
      for (size_t i = 0; i < l.atom.args.size() && compatible; ++i) {
        const language::Term& a = l.atom.args[i];
        const language::Term& b = g.atom.args[i];
        if (a.is_variable() != b.is_variable()) compatible = false;
        if (!a.is_variable() && !language::TermsMatch(a, b)) compatible = false;
      }
      if (!compatible) continue;
      for (size_t i = 0; i < l.atom.args.size(); ++i) {
        const language::Term& a = l.atom.args[i];
        const language::Term& b = g.atom.args[i];
        if (!a.is_variable() || map.count(a.name()) || used.count(b.name())) continue;
        map[a.name()] = b.name();
        used.insert(b.name());
      }
    }
  }
  return map;
}

PlanCheck CheckPlan(const InducedPlan& plan, const world::World& initial,
                    const world::RelationOptions& relation_options) {
  PlanCheckOptions o;
  o.relations = relation_options;
  return CheckPlan(plan, initial, o);
}

PlanCheck CheckPlan(const InducedPlan& plan, const world::World& initial,
                    const PlanCheckOptions& check_options) {
  const world::RelationOptions& relation_options = check_options.relations;
  PlanCheck out;
  // space atoms with a variable type are enumerated from the stored atoms: report them for
  // every place the plan mentions
  world::RelationOptions options = relation_options;
  for (const auto& p : plan.plans.plans) {
    CollectPositions(p.pre, &options.extra_places);
    CollectPositions(p.post, &options.extra_places);
    CollectPositions(p.body, &options.extra_places);
  }
  Walker walker{plan, options, initial, &out, check_options.max_loop_iterations};
  out.precondition_holds = walker.Holds(plan.precondition);
  if (!out.precondition_holds) walker.Fail("the plan's precondition does not hold initially");
  const bool ran = walker.Run(plan.main().body);
  out.intention_reached = walker.Holds(language::Condition::FromConjunction(plan.intention));
  if (ran && !out.intention_reached) walker.Fail("the intention does not hold at the end");
  out.ok = out.precondition_holds && ran && out.intention_reached;
  out.final_world = walker.w;

  // the demonstration without its dropped groups: every kept group's demonstrated
  // pick-and-place, in order, with its precondition checked when it starts, whatever the plan's
  // branch conditions say; the intention must hold at the end
  PlanCheck replay;
  Walker again{plan, options, initial, &replay, check_options.max_loop_iterations};
  bool replayed = true;
  for (size_t k = 0; k < plan.forward.groups.size() && replayed; ++k) {
    if (plan.roles[k] == GroupRole::kSuperfluous) continue;
    const language::Operator* gp = plan.plans.Find(plan.forward.groups[k].name);
    for (const auto& l : plan.loops) {
      if (std::find(l.groups.begin(), l.groups.end(), static_cast<int>(k)) != l.groups.end()) {
        gp = plan.plans.Find(l.body_plan);
      }
    }
    if (!gp) {
      replayed = again.Fail("no plan for " + plan.forward.groups[k].name);
      break;
    }
    replayed = again.RunGroup(static_cast<int>(k), *gp);
  }
  out.reached_without_dropped =
      replayed && again.Holds(language::Condition::FromConjunction(plan.intention));
  out.without_dropped_reason = replay.reason;
  if (replayed && !out.reached_without_dropped) {
    out.without_dropped_reason = "the intention does not hold at the end";
  }
  if (!out.reached_without_dropped && out.reason.empty()) {
    out.reason = "without the dropped groups: " + out.without_dropped_reason;
  }
  out.ok = out.ok && out.reached_without_dropped;
  return out;
}

}  // namespace rpd::induction
