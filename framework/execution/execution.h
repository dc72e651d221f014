#pragma once

// Plan execution and scoring (DESIGN.md section 11; seed section 3.3):
//   1. selection: plans whose postcondition matches the goal (phase 1), then whose precondition
//      unifies with the world (phase 2); greedy (the first plan found, the seed) or cost-based (the
//      smallest estimated path length / time, the seed's future work);
//   2. instantiation: one binding of the unification (random, seeded through
//      core::DeriveStream(seed, key, "instantiation"), the first, or the cheapest);
//   3. sequencing on the world model: branch and loop conditions are evaluated on the world as it
//      is when they are reached; each group's BO frames are recomputed from the bound object's
//      pose (frames before the grip follow the object, frames from the transfer to the place on
//      follow the target place); the result is a flat BO program;
//   4. execution: symbolic (the world model only: IK checked if a robot is given) or on the
//      Simbody PUMA (IK, servo, gripper, grasp welds); the final world is taken from the
//      simulated geometry (released objects settle on the support below: the simulator has no
//      contact) and the goal is checked on it.
// Failures are outcomes (a class and a reason), never exceptions.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "framework/induction/knowledge_base.h"
#include "framework/language/condition.h"
#include "framework/language/operator.h"
#include "framework/language/symbolic_state.h"
#include "framework/robot/robot_model.h"
#include "framework/robot/simulated_robot.h"
#include "framework/trace/bo_sequence.h"
#include "framework/world/relations.h"
#include "framework/world/scenario.h"
#include "framework/world/world.h"

namespace rpd::execution {

/// The outcome classes of one execution.
enum class OutcomeClass {
  kSucceeded,         // the goal holds in the final world
  kNotApplicable,     // no plan's postcondition matches the goal or no precondition holds
  kIkUnreachable,     // a BO frame has no inverse-kinematics solution (or a line is infeasible)
  kCollision,         // the held object or the tool passes through a support or container, or
                      // a released object overlaps another object
  kGripMissed,        // a grip closed on nothing (the program ran on to its end)
  kObjectDropped,     // a released object found no support below it (precedes grip_missed)
  kGoalNotReached,    // the program ran but the goal does not hold in the final world
  kSimulationFailed,  // the simulator failed (NaN, not settled)
};
/// "succeeded", "not_applicable", "ik_unreachable", "collision", "grip_missed",
/// "object_dropped", "goal_not_reached", "simulation_failed".
std::string_view OutcomeClassName(OutcomeClass c);

enum class SelectionPolicy { kGreedy, kCost };
enum class InstantiationPolicy { kFirst, kRandom, kCheapest };
/// "greedy" | "cost"; throws rpd::ConfigError naming the choices otherwise.
SelectionPolicy ParseSelectionPolicy(std::string_view name);
/// "first" | "random" | "cheapest"; throws rpd::ConfigError otherwise.
InstantiationPolicy ParseInstantiationPolicy(std::string_view name);

struct ExecutablePlan;

struct ExecutionOptions {
  SelectionPolicy selection = SelectionPolicy::kGreedy;
  InstantiationPolicy instantiation = InstantiationPolicy::kRandom;
  /// Run on the Simbody robot (needs `robot`); false: symbolic execution on the world model.
  bool simulate = false;
  /// The robot: IK in symbolic mode, the simulated arm otherwise (nullptr: symbolic, no IK).
  const robot::RobotModel* robot = nullptr;
  robot::SimulationConfig simulation;
  robot::MotionLimits limits;
  world::RelationOptions relations;
  /// Seed and trial key of the random instantiation stream.
  std::uint64_t seed = 0;
  std::string key = "world";
  /// Largest number of bindings considered per plan (cost estimate, random choice).
  std::size_t max_bindings = 64;
  /// Largest number of loop iterations before the run is stopped (goal_not_reached).
  int max_loop_iterations = 1000;
  /// Symbolic time model: TCP speed (m/s) and the time of one grip or ungrip (s).
  double estimate_speed = 0.1;
  double estimate_grip_time = 0.5;
  /// Collision checks sample motions every this many metres.
  double collision_step = 0.004;
  /// A depart or transfer target beyond the arm's reach is lowered to the highest reachable
  /// height, by at most this much (metres; 0: never).
  double max_reach_lowering = 0.03;
  /// Mass of a simulated object whose world entry gives none, kg.
  double default_object_mass = 0.05;
  /// The knowledge base's plans, for calls of stored plans used as macros: a call whose name is
  /// not a plan of the executed plan's own file runs the stored plan of that name (its parameters
  /// bound from the call's arguments, its precondition unified with the world when the call is
  /// reached). nullptr: SelectPlan, ExecuteInWorld and EvaluatePlans use their candidate list.
  /// Must outlive the execution.
  const std::vector<ExecutablePlan>* macros = nullptr;
  /// Largest depth of macro calls within macro calls.
  int max_macro_depth = 8;
};

/// A plan that can be executed: the stored plan file (plans[0] the plan, then its group plans)
/// and its knowledge-base entry (group frames).
struct ExecutablePlan {
  language::PlanFile file;
  induction::KnowledgeEntry entry;
  const language::Operator& main() const { return file.plans.front(); }
};
/// Every plan of a knowledge base, in index order. Throws what KnowledgeBase::Load throws.
std::vector<ExecutablePlan> LoadPlans(const induction::KnowledgeBase& kb);
/// The stored form of one plan.
ExecutablePlan FromStored(const induction::StoredPlan& stored);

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
};
/// Selects a plan for `world` and `goal` (see the file comment) and instantiates it.
Selection SelectPlan(const std::vector<ExecutablePlan>& plans, const world::World& world,
                     const language::Condition& goal, const ExecutionOptions& options);

/// One group (manipulation) as executed.
struct ExecutedGroup {
  std::string plan;
  std::string object;
  Eigen::Vector3d from = Eigen::Vector3d::Zero();  // object reference point, metres
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
  bool needless = false;  // neither in the goal nor freeing a later group's place
};

/// The flat program of an instantiated plan, sequenced on the world model.
struct SequencedProgram {
  language::Program program;
  std::vector<ExecutedGroup> groups;
  int branches_taken = 0;
  int branches_skipped = 0;
  int loop_iterations = 0;
};

/// The outcome of one execution in one world.
struct ExecutionOutcome {
  OutcomeClass outcome = OutcomeClass::kNotApplicable;
  std::string reason;
  std::string plan;  // the executed plan ("" when none)
  bool applicable = false;
  bool succeeded = false;
  SequencedProgram sequenced;
  int needless_manipulations = 0;
  double path_length = 0.0;     // metres of TCP path
  double execution_time = 0.0;  // seconds (simulated, or estimated in symbolic mode)
  double wall_time = 0.0;       // seconds
  world::World final_world;
};

/// Selects, instantiates, sequences and executes (the full system, one trial).
ExecutionOutcome ExecuteInWorld(const std::vector<ExecutablePlan>& plans, const world::World& world,
                                const language::Condition& goal, const ExecutionOptions& options);
/// The same for one plan (still checked: goal match and precondition).
ExecutionOutcome ExecutePlanInWorld(const ExecutablePlan& plan, const world::World& world,
                                    const language::Condition& goal,
                                    const ExecutionOptions& options);
/// Sequences `plan` under `binding` from `world` and runs the program (no selection, no
/// precondition check).
ExecutionOutcome ExecuteInstantiated(const ExecutablePlan& plan, const language::Binding& binding,
                                     const world::World& world, const language::Condition& goal,
                                     const ExecutionOptions& options);
/// Runs a ready program (no plan): used by direct repetition.
ExecutionOutcome ExecuteProgram(const language::Program& program, const world::World& world,
                                const language::Condition& goal, const ExecutionOptions& options);

/// Direct repetition (the seed's "RPD with direct repetition"): the demonstrated BOs with their
/// frames unchanged, replayed without selection or checks.
language::Program DirectRepetitionProgram(const trace::BoSequence& demonstration);
ExecutionOutcome ExecuteDirectRepetition(const trace::BoSequence& demonstration,
                                         const world::World& world, const language::Condition& goal,
                                         const ExecutionOptions& options);

/// VAL II text of an outcome's program (language::ValIITranslator).
std::string ValIIProgram(const language::Program& program, std::string_view name);

/// A test world with its label (true when the goal can be reached in it; nullopt: unknown).
struct LabelledWorld {
  std::string name;
  world::World world;
  std::optional<bool> feasible;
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
AggregateMetrics Aggregate(const std::vector<ExecutionOutcome>& outcomes,
                           const std::vector<LabelledWorld>& worlds);
/// Runs ExecuteInWorld in every world (options.key = the world's name) and aggregates.
AggregateMetrics EvaluatePlans(const std::vector<ExecutablePlan>& plans,
                               const std::vector<LabelledWorld>& worlds,
                               const language::Condition& goal, const ExecutionOptions& options,
                               std::vector<ExecutionOutcome>* outcomes = nullptr);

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
/// and those the scenario's demonstration moved out of the way (`movable_blockers`).
bool GoalFeasible(const world::World& world, const language::Condition& goal,
                  const std::vector<std::string>& movable_blockers,
                  const world::RelationOptions& options = {}, std::string* reason = nullptr);

}  // namespace rpd::execution
