#pragma once

// Scoring (DESIGN.md section 11): the task of a scenario's test worlds, whether it can be
// reached in a world, whether it was reached, and the metrics over many worlds.
//   in:  a scenario (world::Scenario), a world (world::World), a goal (language::Condition), the
//        outcomes of executions (ExecutionOutcome) and the worlds' labels (LabelledWorld);
//   out: TaskGoal (the goal condition), GoalFeasible (a label with its reason), GoalHolds (the
//        success test), AggregateMetrics (counts per outcome class, refusals, means).

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "framework/execution/execution_options.h"
#include "framework/execution/outcome.h"
#include "framework/language/condition.h"
#include "framework/language/symbolic_state.h"
#include "framework/world/relations.h"
#include "framework/world/scenario.h"
#include "framework/world/world.h"

namespace rpd::execution {

/// A test world with its label (true when the goal can be reached in it; nullopt: unknown).
struct LabelledWorld {
  std::string name;
  world::World world;
  std::optional<bool> feasible;
  std::string reason;  // why the goal cannot be reached (empty when feasible or unknown)
};

/// Metrics of one plan (or baseline) over many worlds.
struct AggregateMetrics {
  int worlds = 0;
  int applicable = 0;
  int succeeded = 0;
  int refused = 0;            // not applicable
  int correctly_refused = 0;  // refused and labelled infeasible
  int wrongly_refused = 0;    // refused and labelled feasible
  int needless_manipulations = 0;
  std::map<std::string, int> outcomes;  // class name -> count
  double mean_path_length = 0.0;        // over succeeded runs, metres
  double mean_execution_time = 0.0;     // over succeeded runs, seconds
  double success_rate() const { return worlds ? double(succeeded) / worlds : 0.0; }
};
/// outcomes[i] was run in worlds[i] (a missing label counts as unknown).
AggregateMetrics Aggregate(const std::vector<ExecutionOutcome>& outcomes,
                           const std::vector<LabelledWorld>& worlds);

/// The task a scenario poses in its test worlds: its true intention's goal atoms, with
///  - every constant listed in `intention.goal_variables` turned into a variable (`cub1` ->
///    `?cub1`): the intended generalization, so that a loop that fills a pallet in another order
///    or with other cubes still reaches the goal;
///  - the millimetre `position` of an object whose placement an `in`/`on` atom already states
///    dropped: a demonstrated placement differs from the script's by a few millimetres (more than
///    the language's 1 mm tolerance), and the container is what the user asked for.
/// Shared by `rpd run` (experiment pipeline), `rpd worlds` and `rpd execute --scenario`.
language::Condition TaskGoal(const world::Scenario& scenario);

/// Whether `goal` holds in `state` under a binding that maps distinct variables to distinct
/// terms (?cub1 and ?cub2 are two cubes): the success test of an execution.
bool GoalHolds(const language::Condition& goal, const language::SymbolicState& state);

/// Whether the goal can be reached in a test world, decided on its geometry: every goal literal
/// in(O, C) / position(O, p) needs O present and C's place (or p) free of objects other than O
/// and those the scenario's demonstration moved out of the way (`movable_blockers`:
/// world::Scenario::EnablingObjects). Goal variables are counted: distinct object variables (first
/// argument of in, on, position, type; second of on) need distinct objects of their type
/// (type(?o, T)), a constant container or support must exist, position(?o, p) must be free of
/// objects that could not be ?o, and container variables (in(?o, ?c)) need as many compartments
/// that are empty or hold an object of a needed type. `reason` says what is missing ("3 cube
/// object(s) needed, 2 present").
///
/// `eligible` (optional) says which objects a goal variable may stand for (its name without `?`,
/// an object of the world): only objects for which it holds for some object variable of their
/// type are counted (DrawTestWorlds passes the scenario's: GoalObjectEligibility). Empty: every
/// object of the type counts.
using GoalEligibility =
    std::function<bool(const std::string& variable, const world::Object& object)>;
bool GoalFeasible(const world::World& world, const language::Condition& goal,
                  const std::vector<std::string>& movable_blockers,
                  const world::RelationOptions& options = {}, std::string* reason = nullptr,
                  const GoalEligibility& eligible = {});

/// The objects a scenario's task is about, in `world`: goal variable ?v (intention.goal_variables)
/// may stand for object x when x satisfies the keep literals of v's selection criterion
/// (intention.criteria, v replaced by x: "any cube on the tray", not a cube already standing in
/// another bin) or already satisfies one of the goal's in / on literals of ?v (a part already in
/// its slot needs no move). A variable without a criterion may stand for any object.
GoalEligibility GoalObjectEligibility(const world::Scenario& scenario,
                                      const language::Condition& goal, const world::World& world,
                                      const world::RelationOptions& options = {});

namespace internal {

class Executor;

/// The bindings that make `goal` true in `state` and map distinct variables to distinct terms.
std::vector<language::Binding> InjectiveBindings(const language::Condition& goal,
                                                 const language::SymbolicState& state);

/// The outcome of a finished run: the executor's first abort, else a dropped object, else a missed
/// grip, else succeeded when the goal holds in the final world (GoalHolds), else goal_not_reached;
/// with the needless manipulations marked (an executed group whose object is not named in the goal,
/// takes none of its variables in a binding that makes it true at the end, and whose pick place
/// does not overlap a later group's target) and the metrics of the run.
ExecutionOutcome Finish(Executor& ex, SequencedProgram seq, const world::World& initial,
                        const language::Condition& goal, const ExecutionOptions& o,
                        std::chrono::steady_clock::time_point t0);

}  // namespace internal
}  // namespace rpd::execution
