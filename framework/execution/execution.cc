#include "framework/execution/execution.h"

#include <chrono>
#include <cmath>

#include "framework/core/error.h"
#include "framework/execution/backend.h"
#include "framework/execution/executor.h"
#include "framework/execution/sequencing.h"
#include "framework/execution/valii_run_internal.h"
#include "framework/language/translator.h"

namespace rpd::execution {

using language::BasicOperation;
using language::Binding;
using language::Condition;
using trace::BoKind;

ExecutionOutcome ExecuteInstantiated(const ExecutablePlan& plan, const Binding& binding,
                                     const world::World& world, const Condition& goal,
                                     const ExecutionOptions& options) {
  return internal::RunInstantiated(plan, binding, world, goal, options, /*dry_run=*/false);
}

ExecutionOutcome ExecuteInWorld(const std::vector<ExecutablePlan>& plans, const world::World& world,
                                const Condition& goal, const ExecutionOptions& given) {
  ExecutionOptions options = given;
  if (options.macros == nullptr) options.macros = &plans;
  const auto t0 = std::chrono::steady_clock::now();
  const Selection s = SelectPlan(plans, world, goal, options);
  if (!s.applicable) {
    ExecutionOutcome out;
    out.outcome = OutcomeClass::kNotApplicable;
    out.reason = s.reason;
    out.final_world = world;
    out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }
  ExecutionOutcome out = ExecuteInstantiated(plans[s.plan_index], s.binding, world, goal, options);
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

ExecutionOutcome ExecutePlanInWorld(const ExecutablePlan& plan, const world::World& world,
                                    const Condition& goal, const ExecutionOptions& options) {
  return ExecuteInWorld(std::vector<ExecutablePlan>{plan}, world, goal, options);
}

ExecutionOutcome ExecuteProgram(const language::Program& program, const world::World& world,
                                const Condition& goal, const ExecutionOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (options.simulate) {
    // the program that is scored is the program that is emitted
    if (options.robot == nullptr) {
      throw ConfigError("execution: simulate is set but no robot model is given");
    }
    ExecutionOutcome out =
        internal::RunTranslated(program, SequencedProgram{}, std::nullopt, world, goal, options);
    out.plan = "program";
    out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }
  auto backend = internal::MakeBackend(options, false);
  internal::Executor ex(world, options, backend.get());
  if (ex.Start()) {
    for (const BasicOperation& bo : program) {
      if (!ex.Step(bo)) break;
    }
  }
  ExecutionOutcome out = internal::Finish(ex, SequencedProgram{}, world, goal, options, t0);
  out.plan = "program";
  return out;
}

language::Program DirectRepetitionProgram(const trace::BoSequence& demonstration) {
  language::Program p;
  for (const trace::DemoBo& bo : demonstration.bos) {
    if (bo.kind == BoKind::kGrip || bo.kind == BoKind::kUngrip) {
      p.push_back(BasicOperation::Grip(bo.kind, language::Frame{bo.p_end_W, {}},
                                       std::isnan(bo.grip_counts) ? 0.0 : bo.grip_counts));
    } else {
      p.push_back(BasicOperation::Motion(bo.kind, language::Frame{bo.p_start_W, {}},
                                         language::Frame{bo.p_end_W, {}}));
    }
  }
  return p;
}

ExecutionOutcome ExecuteDirectRepetition(const trace::BoSequence& demonstration,
                                         const world::World& world, const Condition& goal,
                                         const ExecutionOptions& options) {
  ExecutionOutcome out =
      ExecuteProgram(DirectRepetitionProgram(demonstration), world, goal, options);
  out.plan = "direct_repetition";
  return out;
}

std::string ValIIProgram(const language::Program& program, std::string_view name) {
  return language::ValIITranslator().Translate(program, name);
}

AggregateMetrics EvaluatePlans(const std::vector<ExecutablePlan>& plans,
                               const std::vector<LabelledWorld>& worlds, const Condition& goal,
                               const ExecutionOptions& options,
                               std::vector<ExecutionOutcome>* outcomes) {
  std::vector<ExecutionOutcome> all;
  for (const LabelledWorld& w : worlds) {
    ExecutionOptions o = options;
    o.key = w.name;
    all.push_back(ExecuteInWorld(plans, w.world, goal, o));
  }
  AggregateMetrics m = Aggregate(all, worlds);
  if (outcomes != nullptr) *outcomes = std::move(all);
  return m;
}

}  // namespace rpd::execution
