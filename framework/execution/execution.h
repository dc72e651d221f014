#pragma once

// Plan execution and scoring (DESIGN.md section 11; seed section 3.3), the public header of
// rpd::execution (it includes the stage headers, so one include gives the whole public API):
//   execution_options.h  ExecutionOptions, ExecutablePlan, the policy names;
//   selection.h          MatchGoal, SelectPlan (which plan, which instantiation);
//   instantiation.h      Instantiations, MapLoopVariables (binding a plan's variables);
//   outcome.h            OutcomeClass, SequencedProgram, ExecutionOutcome;
//   scoring.h            TaskGoal, GoalFeasible, GoalHolds, Aggregate, LabelledWorld;
//   test_worlds.h        DrawTestWorlds, SaveLabelledWorlds, LoadLabelledWorlds;
//   plan_check.h         CheckPlan (an induced plan executed on its demonstration's world);
//   valii_run.h          RunValII (a VAL II program run from a world: simulated execution runs
//                        the translated program through it).
// This header: the entry points. One trial is
//   1. selection (SelectPlan); 2. instantiation (one binding of the unification);
//   3. sequencing on the world model, by the plan interpreter (sequencing.h): branch and loop
//      conditions are evaluated on the world as it is when they are reached; each group's BO
//      frames are recomputed from the bound object's pose (frames before the grip follow the
//      object, frames from the transfer to the place on follow the target place);
//   4. execution: symbolic (the world model only: IK checked if a robot is given) or on the
//      Simbody PUMA (IK, servo, gripper, grasp welds); the final world is taken from the
//      simulated geometry (released objects settle on the support below: the simulator has no
//      contact) and the goal is checked on it.
//   in:  candidate plans, a world, a goal, ExecutionOptions;
//   out: ExecutionOutcome (and AggregateMetrics over many worlds).
// Failures are outcomes (a class and a reason), never exceptions.

#include <string>
#include <string_view>
#include <vector>

#include "framework/execution/execution_options.h"
#include "framework/execution/instantiation.h"
#include "framework/execution/outcome.h"
#include "framework/execution/plan_check.h"
#include "framework/execution/scoring.h"
#include "framework/execution/selection.h"
#include "framework/execution/test_worlds.h"
#include "framework/execution/valii_run.h"
#include "framework/language/condition.h"
#include "framework/language/operator.h"
#include "framework/trace/bo_sequence.h"
#include "framework/world/world.h"

namespace rpd::execution {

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

/// Runs ExecuteInWorld in every world (options.key = the world's name) and aggregates.
AggregateMetrics EvaluatePlans(const std::vector<ExecutablePlan>& plans,
                               const std::vector<LabelledWorld>& worlds,
                               const language::Condition& goal, const ExecutionOptions& options,
                               std::vector<ExecutionOutcome>* outcomes = nullptr);

}  // namespace rpd::execution
