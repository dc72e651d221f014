// rpd robot info URDF: what rpd::robot makes of a robot description (exit 2 with the loader's
// message on a malformed file).

#include <cstdio>
#include <string>

#include "framework/cli/command_registry.h"
#include "framework/robot/robot_info.h"
#include "framework/robot/robot_model.h"

namespace rpd::cli {
namespace {

void AddRobotCommands(CLI::App& app) {
  auto* robot = app.add_subcommand("robot", "inspect robot descriptions");
  robot->require_subcommand(1);
  auto* info = robot->add_subcommand(
      "info", "joints, limits, masses, tool pose at zero configuration and estimated reach");
  auto urdf = std::make_shared<std::string>();
  info->add_option("URDF", *urdf, "robot description (URDF file)")->required();
  info->callback([urdf] {
    const robot::RobotModel model = robot::LoadRobotModel(*urdf);  // throws rpd::Error: exit 2
    std::fputs(robot::DescribeRobot(model).c_str(), stdout);
  });
}
RPD_REGISTER_COMMANDS(AddRobotCommands);

}  // namespace
}  // namespace rpd::cli
