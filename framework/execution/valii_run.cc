#include "framework/execution/valii_run.h"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/execution/backend.h"
#include "framework/execution/executor.h"
#include "framework/execution/scoring.h"
#include "framework/execution/valii_run_internal.h"
#include "framework/language/term.h"
#include "framework/language/translator.h"

namespace rpd::execution {

using language::BasicOperation;
using language::ValIICommand;
using trace::BoKind;

namespace {

bool IsJointKind(BoKind k) { return k == BoKind::kTransfer; }

// The BO that stands for command `c` (the planned one `p`, when given, for its kind and object).
BasicOperation ToBo(const ValIICommand& c, const Eigen::Vector3d& tool, const BasicOperation* p) {
  const language::Frame here{tool, {}};
  if (c.kind == ValIICommand::Kind::kOpen || c.kind == ValIICommand::Kind::kClose) {
    const BoKind kind = c.kind == ValIICommand::Kind::kClose ? BoKind::kGrip : BoKind::kUngrip;
    BasicOperation bo = BasicOperation::Grip(kind, here, 0.0);
    bo.width_counts.reset();
    if (p != nullptr && p->kind == kind) {
      bo.object = p->object;
      bo.width_counts = p->width_counts;
    }
    return bo;
  }
  BoKind kind = c.kind == ValIICommand::Kind::kJoint
                    ? BoKind::kTransfer
                    : (c.depart ? BoKind::kDepart : BoKind::kApproach);
  if (p != nullptr && p->is_motion() &&
      IsJointKind(p->kind) == (c.kind == ValIICommand::Kind::kJoint)) {
    kind = p->kind;
  }
  const language::Frame to{c.X_WT.translation(), Eigen::Quaterniond(c.X_WT.linear()).normalized()};
  return BasicOperation::Motion(kind, here, to);
}

void ScaleSpeed(const ExecutionOptions& base, double percent, ExecutionOptions* o) {
  const double f = percent / 100.0;
  o->limits.linear_speed = base.limits.linear_speed * f;
  o->limits.angular_speed = base.limits.angular_speed * f;
  o->limits.joint_speed_fraction = base.limits.joint_speed_fraction * f;
  o->estimate_speed = base.estimate_speed * f;
}

}  // namespace

namespace internal {

ExecutionOutcome RunValIIAfter(const language::ValIIProgram& program, const world::World& world,
                               const language::Condition& goal, const ExecutionOptions& options,
                               const language::Program* planned, const SequencedProgram* sequenced,
                               const std::optional<PlanningAbort>& planning_abort) {
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::Isometry3d start = ToIsometry(world.manipulator().X_WT.position);
  const std::vector<ValIICommand> commands = language::ValIICommands(program, start);
  // every motion's tool points down (checked before anything runs)
  for (const ValIICommand& c : commands) {
    if (c.kind != ValIICommand::Kind::kJoint && c.kind != ValIICommand::Kind::kStraight) continue;
    const Eigen::Vector3d z = c.X_WT.linear() * Eigen::Vector3d::UnitZ();
    if (z.dot(-Eigen::Vector3d::UnitZ()) < std::cos(language::kOrientationTolerance)) {
      throw rpd::DataError(fmt::format(
          "{}: expected a location whose tool points down (A = 180 degrees: the simulated "
          "gripper grasps from above); got the tool axis ({:.3f}, {:.3f}, {:.3f}) in '{}'",
          c.Where(program), z.x(), z.y(), z.z(), c.statement->text));
    }
  }
  if (planned != nullptr && planned->size() != commands.size()) planned = nullptr;

  ExecutionOptions o = options;  // SPEED changes its limits; the backend reads them per move
  auto backend = MakeBackend(o, /*dry_run=*/false);
  Executor ex(world, o, backend.get());
  bool completed = false;
  if (ex.Start()) {
    double speed = 100.0;
    completed = true;
    for (size_t i = 0; i < commands.size(); ++i) {
      const ValIICommand& c = commands[i];
      if (c.speed != speed) {
        speed = c.speed;
        ScaleSpeed(options, speed, &o);
      }
      if (c.kind == ValIICommand::Kind::kJoint) {
        // the straight lines up to the next joint move: the transfer's arm configuration must
        // let the arm follow them (TransferIk)
        std::vector<world::Pose> lines;
        for (size_t j = i + 1; j < commands.size(); ++j) {
          if (commands[j].kind == ValIICommand::Kind::kJoint) break;
          if (commands[j].kind != ValIICommand::Kind::kStraight) continue;
          lines.emplace_back(commands[j].X_WT.translation(),
                             Eigen::Quaterniond(commands[j].X_WT.linear()).normalized());
        }
        backend->SetLookahead(std::move(lines));
      }
      const BasicOperation bo = ToBo(c, ex.world().manipulator().X_WT.position,
                                     planned != nullptr ? &(*planned)[i] : nullptr);
      if (!ex.Step(bo)) {
        completed = false;
        break;
      }
    }
  }
  // the program ran to its end, but sequencing had stopped there (on the world model)
  if (completed && planning_abort) ex.Abort(planning_abort->outcome, planning_abort->reason);
  ExecutionOutcome out =
      Finish(ex, sequenced ? *sequenced : SequencedProgram{}, world, goal, o, t0);
  out.plan = program.name;
  return out;
}

ExecutionOutcome RunTranslated(language::Program program, const SequencedProgram& sequenced,
                               const std::optional<PlanningAbort>& planning_abort,
                               const world::World& world, const language::Condition& goal,
                               const ExecutionOptions& options) {
  // a motion without a frame stopped sequencing: it cannot be translated (nor run)
  if (!program.empty() && program.back().is_motion() &&
      program.back().destination.kind() != language::Term::Kind::kFrame) {
    program.pop_back();
  }
  std::string text;
  try {
    text = language::ValIITranslator().Translate(program, kValIIProgramName);
    const language::ValIIProgram parsed =
        language::ParseValII(text, std::string(kValIIProgramName) + ".v2");
    ExecutionOutcome out =
        RunValIIAfter(parsed, world, goal, options, &program, &sequenced, planning_abort);
    out.valii = std::move(text);
    return out;
  } catch (const rpd::Error& e) {
    // a translator or reader bug: the world fails, the experiment goes on
    ExecutionOutcome out;
    out.applicable = true;
    out.outcome = OutcomeClass::kSimulationFailed;
    out.reason = fmt::format("VAL II program: {}", e.what());
    out.sequenced = sequenced;
    out.sequenced.program = std::move(program);
    out.final_world = world;
    out.valii = std::move(text);
    return out;
  }
}

}  // namespace internal

ExecutionOutcome RunValII(const language::ValIIProgram& program, const world::World& world,
                          const language::Condition& goal, const ExecutionOptions& options,
                          const language::Program* planned, const SequencedProgram* sequenced) {
  return internal::RunValIIAfter(program, world, goal, options, planned, sequenced, std::nullopt);
}

}  // namespace rpd::execution
