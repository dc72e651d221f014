#include "framework/execution/scoring.h"

#include <algorithm>
#include <functional>
#include <memory>
#include <set>

#include <fmt/format.h>

#include "framework/execution/executor.h"
#include "framework/execution/instantiation.h"
#include "framework/language/text_format.h"
#include "framework/language/world_state.h"

namespace rpd::execution {

using language::Condition;
using language::Conjunction;
using language::Literal;
using language::Term;

using internal::AllLiterals;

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
  return !internal::InjectiveBindings(goal, state).empty();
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

// The goal variables of one disjunct that stand for objects, and those that stand for
// compartments: an object variable is the first argument of in, on, position or type, or the
// second of on (a tower's lower block); a container variable is the second argument of in.
// Counted: enough distinct objects for the distinct object variables, per type (type(?o, T); a
// variable without a type takes any movable object not counted for another), each constant
// container or support named present, enough compartments for the container variables that are
// empty or hold an object the goal could take as one of its variables (a cube already in a slot is
// part of a filled pallet), and the place p of position(?o, p) free of objects other than those
// that could be ?o and the movable blockers. False with `why` set otherwise.
bool GeneralizedPlacementsFeasible(const world::World& world, const Conjunction& d,
                                   const std::vector<std::string>& movable_blockers,
                                   const world::RelationOptions& options,
                                   const GoalEligibility& eligible, std::string* why) {
  std::map<std::string, std::string> type_of;  // object variable -> required type
  std::set<std::string> object_vars, container_vars;
  std::vector<std::pair<std::string, Eigen::Vector3d>> positions;  // position(?o, p)
  for (const Literal& l : d) {
    if (l.negated || l.atom.args.size() != 2 || !l.atom.args[0].is_variable()) continue;
    const std::string& v = l.atom.args[0].name();
    const Term& t = l.atom.args[1];
    const std::string& p = l.atom.predicate;
    if (p != "type" && p != "in" && p != "on" && p != "position") continue;
    object_vars.insert(v);
    if (p == "type" && t.is_symbol()) type_of[v] = t.name();
    if (p == "in" && t.is_variable()) container_vars.insert(t.name());
    if (p == "on" && t.is_variable()) object_vars.insert(t.name());
    if (p == "position" && t.kind() == Term::Kind::kPosition)
      positions.emplace_back(v, t.position());
    if (p == "in" && t.is_symbol() && !world.FindCompartment(t.name())) {
      *why = fmt::format("no compartment {}", t.name());
      return false;
    }
    if (p == "on" && t.is_symbol() && world.FindObject(t.name()) == nullptr &&
        !world.FindCompartment(t.name())) {
      *why = fmt::format("no support {}", t.name());
      return false;
    }
  }
  std::map<std::string, int> needed;  // type ("" any) -> distinct object variables
  for (const auto& v : object_vars) ++needed[type_of.count(v) ? type_of[v] : ""];
  int movable = 0, committed = 0;
  for (const world::Object& x : world.objects()) movable += x.movable() ? 1 : 0;
  for (const auto& [type, n] : needed) {
    if (type.empty()) continue;
    // an object counts when some variable of its type may stand for it
    const auto may_be = [&](const world::Object& x) {
      if (!eligible) return true;
      for (const auto& v : object_vars) {
        const auto t = type_of.find(v);
        if (t != type_of.end() && t->second == type && eligible(v, x)) return true;
      }
      return false;
    };
    const auto have = std::count_if(
        world.objects().begin(), world.objects().end(),
        [&](const world::Object& x) { return x.movable() && x.type == type && may_be(x); });
    if (have < n) {
      *why = fmt::format("{} {} object(s) needed, {} present", n, type, have);
      return false;
    }
    committed += n;
  }
  if (needed.count("") && movable - committed < needed[""]) {
    *why = fmt::format("{} movable object(s) needed, {} present", committed + needed[""], movable);
    return false;
  }
  for (const auto& [v, p] : positions) {
    // the objects that could be ?v do not block its place, nor do the movable blockers
    std::vector<std::string> ignore = movable_blockers;
    const std::string type = type_of.count(v) ? type_of[v] : "";
    for (const world::Object& x : world.objects()) {
      if (x.movable() && (type.empty() || x.type == type)) ignore.push_back(x.name);
    }
    // (an untyped variable: no shape to ask space for)
    if (!type.empty() && world.TypeShape(type) &&
        !world::HasSpace(world, type, p, options, ignore)) {
      *why = fmt::format("{} mm is not free for ?{}", world::FormatPositionMm(p), v);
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
                  const world::RelationOptions& options, std::string* reason,
                  const GoalEligibility& eligible) {
  std::string why;
  for (const Conjunction& d : goal.disjuncts()) {
    bool ok = GeneralizedPlacementsFeasible(world, d, movable_blockers, options, eligible, &why);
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

GoalEligibility GoalObjectEligibility(const world::Scenario& scenario, const Condition& goal,
                                      const world::World& world,
                                      const world::RelationOptions& options) {
  // per goal variable: the conditions of which one must hold with the variable bound to x
  std::map<std::string, std::vector<Conjunction>> any_of;
  for (const world::CriterionConfig& c : scenario.intention().criteria) {
    if (!Listed(scenario.intention().goal_variables, c.object) || c.keep.empty()) continue;
    Conjunction keep;
    for (const std::string& text : c.keep) {
      const Condition parsed = language::ParseCondition(text, "criteria.keep");
      for (const Conjunction& d : parsed.disjuncts()) {
        for (Literal l : d) {
          for (Term& t : l.atom.args) {
            if (t.is_symbol() && t.name() == c.object) t = Term::Variable(c.object);
          }
          keep.push_back(std::move(l));
        }
      }
    }
    any_of[c.object].push_back(std::move(keep));
  }
  if (any_of.empty()) return {};
  for (const Conjunction& d : goal.disjuncts()) {
    for (const Literal& l : d) {
      if (l.negated || l.atom.args.size() != 2 || !l.atom.args[0].is_variable()) continue;
      if (l.atom.predicate != "in" && l.atom.predicate != "on") continue;
      const auto it = any_of.find(l.atom.args[0].name());
      if (it != any_of.end()) it->second.push_back(Conjunction{l});
    }
  }
  auto state = std::make_shared<language::SymbolicState>(language::StateOf(world, options));
  return [state, any_of](const std::string& variable, const world::Object& x) {
    const auto it = any_of.find(variable);
    if (it == any_of.end()) return true;
    const language::Binding bound{{variable, Term::Symbol(x.name)}};
    return std::any_of(it->second.begin(), it->second.end(), [&](const Conjunction& c) {
      return !language::Unify(c, *state, bound).empty();
    });
  };
}

namespace internal {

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

namespace {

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

}  // namespace

ExecutionOutcome Finish(Executor& ex, SequencedProgram seq, const world::World& initial,
                        const Condition& goal, const ExecutionOptions& o,
                        std::chrono::steady_clock::time_point t0) {
  ExecutionOutcome out;
  out.applicable = true;
  seq.program = ex.program();
  const std::vector<language::Binding> satisfying =
      InjectiveBindings(goal, language::StateOf(ex.world(), o.relations));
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

}  // namespace internal
}  // namespace rpd::execution
