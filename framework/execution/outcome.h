#pragma once

// What one execution in one world produces (the output of every entry point of execution.h):
//   OutcomeClass       the class of the outcome, with its name for tables and the results database;
//   SequencedProgram   the flat BO program the interpreter produced, with the executed groups;
//   ExecutionOutcome   class, reason, plan, the program, metrics (needless manipulations, path
//                      length, execution and wall time) and the final world.
// Failures are outcomes (a class and a reason), never exceptions.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "framework/language/operator.h"
#include "framework/world/world.h"

namespace rpd::execution {

/// The outcome classes of one execution.
enum class OutcomeClass {
  kSucceeded,         // the goal holds in the final world
  kNotApplicable,     // no plan's postcondition matches the goal or no precondition holds
  kIkUnreachable,     // a BO frame has no inverse-kinematics solution (or a line is infeasible)
  kCollision,         // the held object or the tool passes through a support or container, or
                      // a released object overlaps another object
  kGripMissed,        // a grip closed on nothing, or on another object than the one it names
                      // (the program ran on to its end)
  kObjectDropped,     // a released object found no support below it (precedes grip_missed)
  kGoalNotReached,    // the program ran but the goal does not hold in the final world
  kSimulationFailed,  // the simulator failed (NaN, not settled)
};
/// "succeeded", "not_applicable", "ik_unreachable", "collision", "grip_missed",
/// "object_dropped", "goal_not_reached", "simulation_failed".
std::string_view OutcomeClassName(OutcomeClass c);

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
  std::string valii;  // simulated runs: the VAL II text that ran (valii_run.h); else empty
};

}  // namespace rpd::execution
