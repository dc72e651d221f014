#pragma once

// Running a VAL II program (language/valii.h) from a world: the program that is scored is the
// program that is emitted. Simulated plan execution (ExecutionOptions::simulate) sequences the
// plan on the world model, translates the flat BO program with language::ValIITranslator, reads
// the text back and runs it here, on the Simbody PUMA, with the executor's checks on the world
// model (README.md "Simulated execution runs the VAL II program").
//   in:  a parsed VAL II program, the initial world, a goal, ExecutionOptions (simulate: the
//        Simbody PUMA, else the world model with IK checks when a robot is given), optionally the
//        BOs it was translated from;
//   out: ExecutionOutcome (class, reason, the BOs as run, path length, time, final world).
// Each command becomes one BO for the executor: MOVE, APPRO, DEPART a transfer (IK from the
// current configuration + a joint move), MOVES, APPROS an approach, DEPARTS a depart (a straight
// line), CLOSEI a grip, OPENI an ungrip; SPEED s scales the motion limits (and the symbolic
// speed) by s / 100 for the motions that follow.

#include <string>

#include "framework/execution/execution_options.h"
#include "framework/execution/outcome.h"
#include "framework/language/condition.h"
#include "framework/language/operator.h"
#include "framework/language/valii.h"
#include "framework/world/world.h"

namespace rpd::execution {

/// Runs `program` from `world`. `planned` (optional): the BOs the program was translated from,
/// one per command; when given and of the same length, a motion takes its BO kind (a straight
/// MOVES that was a depart stays a depart) and a grip the object it expects (a grip that closes on
/// another one is grip_missed). `sequenced` (optional): the groups of the sequencing that made
/// `planned`, scored for needless manipulations on the final world. The program name is the
/// outcome's plan. Throws rpd::DataError "FILE:LINE:COL: ..." when a command cannot be run by
/// this executor (a location whose tool does not point down: the executor and the simulated
/// gripper move the tool pointing down, turned about the vertical by the location's T) before
/// anything runs.
ExecutionOutcome RunValII(const language::ValIIProgram& program, const world::World& world,
                          const language::Condition& goal, const ExecutionOptions& options,
                          const language::Program* planned = nullptr,
                          const SequencedProgram* sequenced = nullptr);

/// The name under which plans are translated for execution ("rpdprogram").
inline constexpr const char* kValIIProgramName = "rpdprogram";

}  // namespace rpd::execution
