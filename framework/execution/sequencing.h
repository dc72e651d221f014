#pragma once

// The plan interpreter (internal to framework/execution): the one place where `if`, `while`,
// `repeat`, calls of group plans and macros are given their meaning. Execution in test worlds
// and the plan check on the demonstration (plan_check.h) both run plans through it; they differ
// only in their Instantiator (instantiation.h) and their backend.
//   in:  an ExecutablePlan (plan file + knowledge-base entry), a binding of its variables, an
//        Executor (world model + backend), an Instantiator;
//   out: the BOs stepped on the executor (its world model follows), and a SequencedProgram (the
//        executed groups, branches taken / skipped, loop iterations).
// Semantics (framework/execution/README.md, "Sequencing"): conditions are unified with the world
// as it is when they are reached; a branch takes one binding of its condition (Choose); a while
// loop checks its condition before each iteration, a repeat loop after each, and a loop still
// running after max_loop_iterations stops the run; a loop condition's binding is carried to the
// body's variables by MapLoopVariables; a call of a group plan binds its parameters from the
// call's arguments, lets the instantiator bind more (BindGroup), binds a still unbound object
// from the group's precondition (without its space literals), takes the release place from the
// instantiator (Place), checks the group's precondition (space at that place) and steps its BOs
// with frames recomputed from the object's pose (frames up to the transfer after the grip) and
// the place (the later ones); a call of another stored plan runs it as a macro.

#include <string>
#include <vector>

#include "framework/core/random.h"
#include "framework/execution/execution_options.h"
#include "framework/execution/executor.h"
#include "framework/execution/instantiation.h"
#include "framework/execution/outcome.h"
#include "framework/language/condition.h"
#include "framework/language/operator.h"
#include "framework/language/symbolic_state.h"

namespace rpd::execution::internal {

class Sequencer {
 public:
  Sequencer(const ExecutablePlan& plan, const ExecutionOptions& o, Executor* ex,
            Instantiator* instantiator)
      : plan_(plan), o_(o), ex_(ex), inst_(instantiator) {}

  /// Runs the plan's body under `binding`. false when the run was aborted (the executor says why).
  bool Run(const language::Binding& binding);
  /// Runs `body` (steps of the plan's file) under `*b`, which it extends.
  bool RunBody(const std::vector<language::Operator>& body, language::Binding* b);
  SequencedProgram& out() { return out_; }

 private:
  struct LoopFrame {
    const language::Operator* loop;
    int iteration;
  };
  language::SymbolicState State() const;
  std::vector<language::Binding> Bindings(const language::Condition& c) const;
  bool RunOp(const language::Operator& op, language::Binding* b, const language::Condition* loop,
             const language::Binding* loop_binding);
  bool RunLoop(const language::Operator& op, language::Binding* b);
  const ExecutablePlan* FindMacro(const std::string& name) const;
  bool RunMacro(const ExecutablePlan& macro, const language::Operator& call,
                const language::Binding& b);
  bool RunCall(const language::Operator& call, const language::Binding& b,
               const language::Condition* loop, const language::Binding* loop_binding);
  bool RunGroup(const language::Operator& group, const induction::KnowledgeGroup& kg,
                language::Binding* gb);

  const ExecutablePlan& plan_;
  const ExecutionOptions& o_;
  Executor* ex_;
  Instantiator* inst_;
  SequencedProgram out_;
  std::vector<LoopFrame> loops_;
  int depth_ = 0;  // of macro calls
};

/// One whole run of `plan` under `binding` from `world`: the backend of the options
/// (MakeBackend), the executor, the interpreter with a PolicyInstantiator on the stream
/// core::DeriveStream(seed, key, "sequencing"), and the outcome scored against `goal`. A dry run
/// (the cost estimate) is symbolic without IK.
ExecutionOutcome RunInstantiated(const ExecutablePlan& plan, const language::Binding& binding,
                                 const world::World& world, const language::Condition& goal,
                                 const ExecutionOptions& options, bool dry_run);

}  // namespace rpd::execution::internal
