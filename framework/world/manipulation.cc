#include "framework/world/manipulation.h"

#include <algorithm>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::world {
namespace {

double HighestTop(const World& world) {
  double z = 0.0;
  for (const Object& o : world.objects()) z = std::max(z, ComputeAabb(o.shape, o.X_WO).max.z());
  return z;
}

}  // namespace

PickAndPlaceResult PickAndPlace(World& world, std::string_view object, const Pose& X_W_target,
                                const PickAndPlaceOptions& options) {
  const Object& o = world.GetObject(object);
  if (!o.movable()) {
    throw DataError(fmt::format("cannot pick '{}': it is a {}", object, RoleName(o.role)));
  }
  if (world.manipulator().held) {
    throw DataError(fmt::format("cannot pick '{}': the manipulator already holds '{}'", object,
                                *world.manipulator().held));
  }
  PickAndPlaceResult result;
  const std::string name = o.name;
  const Shape shape = o.shape;
  const Pose X_WO = o.X_WO;
  const double yaw = YawOf(X_WO);
  const double grasp = options.grasp_height_fraction * shape.Height();
  const double max_opening = world.manipulator().max_opening;

  // approach from above with the jaws open
  const Pose X_WT_grip = Pose::ToolDown(X_WO.position + Eigen::Vector3d(0, 0, grasp), yaw);
  const double width = WidthAlong(shape, X_WO, X_WT_grip.rotation * Eigen::Vector3d::UnitY());
  if (width > max_opening) {
    result.reason = fmt::format("'{}' is {} m wide; the jaws open {} m", name, width, max_opening);
    return result;
  }
  const double travel_z = HighestTop(world) + options.travel_clearance + grasp;
  world.SetOpening(max_opening);
  world.SetToolPose(Pose::ToolDown(
      Eigen::Vector3d(X_WT_grip.position.x(), X_WT_grip.position.y(), travel_z), yaw));
  world.SetToolPose(X_WT_grip);

  // grip what is between the jaws
  const auto found = FindObjectAtTool(world, options.relations);
  if (!found || *found != name) {
    result.reason = fmt::format("the jaws at the grip of '{}' enclose {}", name,
                                found ? "'" + *found + "'" : std::string("nothing"));
    return result;
  }
  world.SetOpening(std::min(width, max_opening));
  world.Attach(name);

  // depart, transfer, approach the target with the object
  const Pose X_TO = world.manipulator().X_TO;
  const Pose X_WT_place = X_W_target * X_TO.Inverse();
  world.SetToolPose(Pose(Eigen::Vector3d(X_WT_grip.position.x(), X_WT_grip.position.y(), travel_z),
                         X_WT_grip.rotation));
  world.SetToolPose(Pose(Eigen::Vector3d(X_WT_place.position.x(), X_WT_place.position.y(),
                                         std::max(travel_z, X_WT_place.position.z())),
                         X_WT_place.rotation));
  world.SetToolPose(X_WT_place);

  // ungrip: the object falls onto its support; depart
  world.SetOpening(max_opening);
  world.Detach();
  const auto place = DropObject(world, name, options.relations);
  const Pose X_WT_released = world.manipulator().X_WT;
  world.SetToolPose(Pose(Eigen::Vector3d(X_WT_released.position.x(), X_WT_released.position.y(),
                                         std::max(travel_z, X_WT_released.position.z())),
                         X_WT_released.rotation));
  if (!place) {
    result.reason = fmt::format("nothing below the target of '{}' to rest on", name);
    return result;
  }
  result.ok = true;
  result.place = *place;
  return result;
}

}  // namespace rpd::world
