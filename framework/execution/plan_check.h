#pragma once

// The plan check: an induced plan executed on the world model of its own demonstration, with the
// demonstration's bindings.
//   in:  induction::InducedPlan (the plan file, intention, roles, loops and forward trace), the
//        demonstration's initial world, PlanCheckOptions;
//   out: PlanCheck (ok and the first failure; the precondition, the intention, the executed
//        groups, loop iterations, the replay without the dropped groups, the final world).
// The check is execution (sequencing.h, the one plan interpreter) on the symbolic backend
// without IK, running the plan's stored form (induction::MakeStoredPlan: what execution runs in
// test worlds), with its own instantiator:
//   - the demonstration's objects bound to themselves (the stored plan's variable ?cyl1 to cyl1,
//     a variable the dialog introduced for a group's object to that object);
//   - each group, and each demonstrated iteration of a loop (in order), picks the object the
//     demonstration moved there and puts it where the demonstration put it;
//   - a loop that goes on past the demonstrated iterations takes an object its condition (mapped
//     onto the body's variables) or else the body's selection binds first, and puts it in the
//     next free compartment of the demonstrated targets' container and type (a pallet) or on the
//     object the previous iteration placed (a tower); a loop that goes on where the demonstration
//     shows neither pattern, or beyond max_loop_iterations, fails;
//   - every other choice takes the first binding (language::CompareBindings order).
// ok when the precondition holds initially, the run completes (every group's precondition holds
// when it starts, no collision, no missed grip, every loop ends) and the intention holds at the
// end (GoalHolds), and the demonstration replayed without its dropped groups (each kept group in
// demonstration order, whatever the branch conditions say) reaches the intention too. Used by the
// experiment pipeline (`reproduces_demonstration`) and the induction's property tests.

#include <string>
#include <vector>

#include "framework/induction/induce.h"
#include "framework/world/relations.h"
#include "framework/world/world.h"

namespace rpd::execution {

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

/// Executes `plan` on `initial` (see the file comment).
PlanCheck CheckPlan(const induction::InducedPlan& plan, const world::World& initial,
                    const world::RelationOptions& options = {});
PlanCheck CheckPlan(const induction::InducedPlan& plan, const world::World& initial,
                    const PlanCheckOptions& options);

}  // namespace rpd::execution
