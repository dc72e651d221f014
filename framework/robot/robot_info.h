#pragma once

// A human-readable description of a loaded robot (what `rpd robot info URDF` prints).

#include <string>

#include "framework/robot/robot_model.h"

namespace rpd::robot {

/// Several lines: the chain's joints (type, limits in rad and deg or m, velocity limits, damping),
/// the body masses, the tool pose at q = 0 (position in m, rotation as roll-pitch-yaw in deg and as
/// a quaternion), the home configuration, the estimated reach (m), the IK solver and the gripper
/// parameters. Never throws.
std::string DescribeRobot(const RobotModel& model);

}  // namespace rpd::robot
