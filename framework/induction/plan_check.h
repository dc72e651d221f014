#pragma once

// A check of an induced plan on the world model (no robot): walks the plan from an initial world,
// evaluating branch conditions and every group's precondition on the relations of the current
// world, and carries each executed group out as the pick-and-place it demonstrated (the object to
// its demonstrated place, world::PickAndPlace). Loops run until their end condition says so (a
// while condition is checked before each iteration, a repeat condition after each), bounded: the
// demonstrated iterations first, then further ones on an object the body's selection binds in the
// current world, put in the next free compartment of the demonstrated targets' container (a
// pallet) or on the object placed last (a tower); a loop that goes on where the demonstration
// shows no further place, or beyond the bound, fails the check. Used by the tests' properties (the
// precondition holds initially, the plan reaches the intention, dropped groups are never needed);
// plan execution proper (instantiating variables in a new world) belongs to framework/execution.

#include <map>
#include <string>
#include <vector>

#include "framework/induction/induce.h"
#include "framework/language/symbolic_state.h"
#include "framework/world/world.h"

namespace rpd::induction {

/// The symbolic state of a world: its extracted relations, with `space(T, p)` at any place decided
/// from the geometry on demand. `world` must outlive the state.
language::SymbolicState StateOf(const world::World& world,
                                const world::RelationOptions& options = {});

/// Maps the variables of a loop condition onto the variables of the loop's body (group) plan by
/// literals of the same predicate whose constants agree: on(?c,tray) ~ on(?v5,tray) maps c -> v5.
/// The loop's positive literals are matched first, against the body's precondition, then its
/// postcondition; each variable on either side is mapped once. Execution binds a loop's body by
/// it, and CheckPlan its iterations beyond the demonstrated ones.
std::map<std::string, std::string> MapLoopVariables(const language::Condition& loop,
                                                    const language::Operator& body);

struct PlanCheck {
  bool ok = false;
  std::string reason;                // the first failure
  bool precondition_holds = false;   // PreC(plan) in the initial world
  bool intention_reached = false;    // the intention in the final world
  std::vector<int> executed_groups;  // 0-based, in order (a loop's body group per iteration)
  int loop_iterations = 0;           // over every loop
  int loop_iterations_beyond_demonstration = 0;  // of those, iterations the demonstration lacks
  /// The demonstration replayed without its dropped groups (each kept group's pick-and-place,
  /// its precondition checked, no branch skipped) reaches the intention: no dropped group is
  /// needed.
  bool reached_without_dropped = false;
  std::string without_dropped_reason;
  world::World final_world;
};

struct PlanCheckOptions {
  world::RelationOptions relations;
  /// A loop still running after this many iterations fails the check.
  int max_loop_iterations = 100;
};

/// Walks `plan` from `initial` (see the file comment). ok when the precondition holds, every
/// executed group's precondition holds when it starts, every pick-and-place succeeds, every loop
/// ends within the bound, the intention holds at the end, and the replay without the dropped
/// groups reaches the intention too.
PlanCheck CheckPlan(const InducedPlan& plan, const world::World& initial,
                    const world::RelationOptions& options = {});
PlanCheck CheckPlan(const InducedPlan& plan, const world::World& initial,
                    const PlanCheckOptions& options);

}  // namespace rpd::induction
