#pragma once

// Plan selection (DESIGN.md section 11; the seed's section 3.3):
//   in:  candidate plans (ExecutablePlan), a world, a goal (language::Condition), ExecutionOptions;
//   out: Selection: the plan chosen and its instantiation, or why none applies.
// Phase 1 (MatchGoal): plans whose postcondition covers every positive literal of some goal
// disjunct. Phase 2: their precondition, with that substitution, unified with the world
// (Instantiations). Greedy takes the first plan found (the seed), cost the one whose chosen
// instantiation has the shortest dry-run TCP path. The instantiation: random (the seed; stream
// core::DeriveStream(seed, key, "instantiation")), first, or cheapest (shortest dry run among up to
// max_bindings).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "framework/execution/execution_options.h"
#include "framework/language/condition.h"
#include "framework/world/world.h"

namespace rpd::execution {

/// Phase 1: the bindings of the plan's variables under which its postcondition covers every
/// positive literal of some goal disjunct (goal variables match any term). nullopt: no match.
std::optional<language::Binding> MatchGoal(const language::Condition& post,
                                           const language::Condition& goal);

/// A selected plan and its instantiation.
struct Selection {
  bool applicable = false;
  std::string reason;         // why nothing was selected
  int plan_index = -1;        // into the candidate list
  language::Binding binding;  // the chosen instantiation
  std::size_t bindings = 0;   // how many the unification offered (up to max_bindings)
  double estimated_cost = 0;  // metres of TCP path (cost policy / cheapest instantiation)
  int goal_matches = 0;       // plans passing phase 1
  int applicable_plans = 0;   // plans passing phase 2 (greedy stops at the first)
  int jointly_refused = 0;    // plans whose precondition holds but no binding's dry run succeeds
};
/// Selects a plan for `world` and `goal` (see the file comment) and instantiates it.
Selection SelectPlan(const std::vector<ExecutablePlan>& plans, const world::World& world,
                     const language::Condition& goal, const ExecutionOptions& options);

}  // namespace rpd::execution
