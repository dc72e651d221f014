#pragma once

// A check of an induced plan on the world model (no robot): walks the plan from an initial world,
// evaluating branch conditions and every group's precondition on the relations of the current
// world, and carries each executed group out as the pick-and-place it demonstrated (the object to
// its demonstrated place, world::PickAndPlace). Loops run their demonstrated iterations (a while
// loop's condition is checked before each). Used by the tests' properties (the precondition holds
// initially, the plan reaches the intention, dropped groups are never needed); plan execution
// proper (instantiating variables in a new world) belongs to framework/execution.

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

struct PlanCheck {
  bool ok = false;
  std::string reason;                 // the first failure
  bool precondition_holds = false;    // PreC(plan) in the initial world
  bool intention_reached = false;     // the intention in the final world
  std::vector<int> executed_groups;   // 0-based, in order
  world::World final_world;
};

/// Walks `plan` from `initial` (see the file comment). ok when the precondition holds, every
/// executed group's precondition holds when it starts, every pick-and-place succeeds and the
/// intention holds at the end.
PlanCheck CheckPlan(const InducedPlan& plan, const world::World& initial,
                    const world::RelationOptions& options = {});

}  // namespace rpd::induction
