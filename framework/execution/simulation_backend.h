#pragma once

// The simulated backend (internal to framework/execution): the BOs run on the Simbody PUMA
// (robot::SimulatedRobot), with the world's fixed surfaces as supports and its movable objects as
// bodies; transfer = IK + MoveJoints, approach/depart = MoveLinear, grip/ungrip = the gripper and
// its weld. IK starts at the robot's home configuration (robot::RobotModel::home).
//   in:  ExecutionOptions (robot, simulation config, motion limits, default object mass), the
//        world model at the start, BO motions and grips;
//   out: MoveReport per motion (ik_unreachable, simulation_failed), the gripped object, released
//        objects' poses read from the simulator.

#include <memory>
#include <optional>
#include <string>

#include "framework/execution/backend.h"

namespace rpd::execution::internal {

/// The simulated backend for `options` (options.robot must be set).
std::unique_ptr<Backend> MakeSimulationBackend(const ExecutionOptions& options);

}  // namespace rpd::execution::internal
