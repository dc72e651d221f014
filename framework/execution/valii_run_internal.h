#pragma once

// Simulated plan execution through the emitted VAL II program (internal to framework/execution):
// the flat BO program a sequencing on the world model produced is translated
// (language::ValIITranslator), read back (language::ParseValII) and run (valii_run.h).
//   in:  the BO program, the sequencing's groups, how sequencing stopped (if it did), the
//        initial world, the goal, the options (simulate);
//   out: ExecutionOutcome of the run of the text (its `valii` holds the text); a program that
//        cannot be translated, read or run is a simulation_failed world ("VAL II program: ...").

#include <optional>
#include <string>

#include "framework/execution/execution_options.h"
#include "framework/execution/outcome.h"
#include "framework/language/condition.h"
#include "framework/language/operator.h"
#include "framework/language/valii.h"
#include "framework/world/world.h"

namespace rpd::execution::internal {

/// Why sequencing on the world model stopped: the run of the program, once it has run to its
/// end, stops with the same class and reason.
struct PlanningAbort {
  OutcomeClass outcome = OutcomeClass::kGoalNotReached;
  std::string reason;
};

/// RunValII, then (when the program ran to its end) `planning_abort` as the run's abort.
ExecutionOutcome RunValIIAfter(const language::ValIIProgram& program, const world::World& world,
                               const language::Condition& goal, const ExecutionOptions& options,
                               const language::Program* planned, const SequencedProgram* sequenced,
                               const std::optional<PlanningAbort>& planning_abort);

/// Translates `program`, reads the text back and runs it.
ExecutionOutcome RunTranslated(language::Program program, const SequencedProgram& sequenced,
                               const std::optional<PlanningAbort>& planning_abort,
                               const world::World& world, const language::Condition& goal,
                               const ExecutionOptions& options);

}  // namespace rpd::execution::internal
