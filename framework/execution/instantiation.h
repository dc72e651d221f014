#pragma once

// Instantiation: binding a plan's variables in a world (DESIGN.md section 11, the seed's
// section 3.3).
//   in:  a plan's precondition (or a branch's, a loop's, a group's condition), a partial binding,
//        the world's symbolic state (language::StateOf);
//   out: the bindings that make it true (Instantiations), the one an instantiator chooses, and
//        where a group releases its object (its target place).
// The interpreter (sequencing.h) leaves every choice to an Instantiator:
//   Choose     which binding of a branch, loop, macro or group condition it takes;
//   BindGroup  what a group binds before it runs, beyond what its call and its loop bound;
//   Place      where the group releases its object.
// PolicyInstantiator is execution's: the InstantiationPolicy (first / random from a seeded stream;
// cheapest is decided by the caller over whole runs), no extra bindings, and the target place of
// the group's postcondition (TargetPlace). The plan check (plan_check.h) has its own: the
// demonstration's objects and places. Loops that re-bind per iteration and places as variables
// (issue 16) are instantiators that bind more in BindGroup (GroupVisit says which iteration of
// which loop runs) and read the place variable in Place.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/core/random.h"
#include "framework/execution/execution_options.h"
#include "framework/induction/knowledge_base.h"
#include "framework/language/condition.h"
#include "framework/language/operator.h"
#include "framework/language/symbolic_state.h"
#include "framework/world/world.h"

namespace rpd::execution {

/// Every binding of `pre` (each disjunct unified with `state`, up to `max_bindings` each) that
/// extends `initial` (whose entries it keeps), sorted by language::CompareBindings, without
/// duplicates. Empty when the precondition does not hold under `initial`.
std::vector<language::Binding> Instantiations(const language::Condition& pre,
                                              const language::Binding& initial,
                                              const language::SymbolicState& state,
                                              std::size_t max_bindings);

/// Maps the variables of a loop condition onto the variables of the loop's body (group) plan by
/// literals of the same predicate whose constants agree: on(?c,tray) ~ on(?v5,tray) maps c -> v5.
/// The loop's positive literals are matched first, against the body's precondition, then its
/// postcondition; each variable on either side is mapped once. The interpreter binds a loop's
/// body by it.
std::map<std::string, std::string> MapLoopVariables(const language::Condition& loop,
                                                    const language::Operator& body);

namespace internal {

/// 0 unless `policy` is random (then a uniform draw from `rng`); n >= 1.
std::size_t ChooseIndex(std::size_t n, InstantiationPolicy policy, core::RandomGenerator* rng);
/// Adds the entries of `from` that `into` lacks.
void MergeBinding(const language::Binding& from, language::Binding* into);
/// Every literal of every disjunct of `c`, in order.
std::vector<language::Literal> AllLiterals(const language::Condition& c);

/// A group the interpreter is about to run.
struct GroupVisit {
  const language::Operator& group;           // its group plan
  const induction::KnowledgeGroup& data;     // its knowledge-base entry (object variable, place)
  const language::Operator* loop = nullptr;  // the innermost loop running it (nullptr: none)
  int iteration = -1;                        // 0-based iteration of that loop (-1: none)
};

/// The interpreter's open choices (see the file comment).
class Instantiator {
 public:
  virtual ~Instantiator() = default;
  /// One of `candidates` (at least one).
  virtual std::size_t Choose(const std::vector<language::Binding>& candidates) = 0;
  /// May add to (or replace in) `binding` the group's bindings before it runs (its parameters
  /// from the call and the loop are in it already). false stops the run with `reason`.
  virtual bool BindGroup(const GroupVisit& visit, const world::World& world,
                         language::Binding* binding, std::string* reason) = 0;
  /// Where the group releases its object (its reference point, metres), given its binding (the
  /// object bound). nullopt stops the run with `reason`.
  virtual std::optional<Eigen::Vector3d> Place(const GroupVisit& visit, const world::World& world,
                                               const language::Binding& binding,
                                               std::string* reason) = 0;
};

/// The target place of a group: for a postcondition literal in(O, C) with C a compartment of the
/// world, C's place point when that is free, else the free spot nearest to it on C's floor (a bin
/// takes several parts), searched on a 5 mm grid with the object's footprint inside the floor;
/// else the place of position(O, p) with p ground; else the demonstrated place.
Eigen::Vector3d TargetPlace(const world::World& world, const language::Operator& group,
                            const induction::KnowledgeGroup& data, const language::Binding& binding,
                            const world::RelationOptions& relations);

/// The place a group's place meaning (KnowledgeGroup::place_meaning, issue 16) gives in `world`,
/// for the group's object bound in `binding`:
///   point   the demonstrated place;
///   free    the free spot nearest to the demonstrated place on the support / in the compartment
///           X of the postcondition's in(O,X) / on(O,X) (X bound: a loop's slot; the one named
///           place_reference first), searched on a 5 mm grid with the object's footprint inside
///           the compartment's floor or the support's top face, collision-checked
///           (world::HasSpace, the object itself ignored);
///   on_top  the top centre of `previous` (the object the group run before released; a named
///           object for another reference) plus place_offset, when it has room there.
/// An empty meaning is TargetPlace. nullopt with `reason` when no such place exists.
std::optional<Eigen::Vector3d> MeaningPlace(
    const world::World& world, const language::Operator& group,
    const induction::KnowledgeGroup& data, const language::Binding& binding,
    const std::string& previous, const world::RelationOptions& relations, std::string* reason);

/// `pre` with every space(T, p) literal at the demonstrated place p of a group whose place is not
/// a point (free / on_top) stated over the place that group would take now: free, the free spot
/// MeaningPlace finds on / in its reference in `world` (kept as it is when there is none);
/// on_top, dropped (the top of a tower being built is decided when the group runs).
language::Condition RestatePlaces(const language::Condition& pre,
                                  const std::vector<induction::KnowledgeGroup>& groups,
                                  const world::World& world,
                                  const world::RelationOptions& relations);

/// Execution's instantiator: choices by policy, no extra bindings, MeaningPlace (TargetPlace for
/// groups without a place meaning); it remembers the object each group released, which is the
/// next group's `previous` (a loop's per-iteration binding of "the tower's top").
class PolicyInstantiator final : public Instantiator {
 public:
  PolicyInstantiator(const ExecutionOptions& options, core::RandomGenerator* rng)
      : o_(options), rng_(rng) {}
  std::size_t Choose(const std::vector<language::Binding>& candidates) override {
    return ChooseIndex(candidates.size(), o_.instantiation, rng_);
  }
  bool BindGroup(const GroupVisit&, const world::World&, language::Binding*,
                 std::string*) override {
    return true;
  }
  std::optional<Eigen::Vector3d> Place(const GroupVisit& visit, const world::World& world,
                                       const language::Binding& binding,
                                       std::string* reason) override {
    auto p = MeaningPlace(world, visit.group, visit.data, binding, previous_, o_.relations, reason);
    auto it = binding.find(visit.data.object);
    previous_ = it == binding.end() ? visit.data.object : it->second.name();
    return p;
  }

 private:
  const ExecutionOptions& o_;
  core::RandomGenerator* rng_;
  std::string previous_;  // the object the last group released
};

}  // namespace internal
}  // namespace rpd::execution
