#pragma once

// A pick-and-place carried out on the world model with the mutation API only (no robot): the tool
// moves above the object, descends with open jaws, grips what is between them, lifts, travels,
// lowers the object to its target, releases it (it falls onto its support) and departs. Used to
// apply a scenario's demonstration script to its initial world, and as the reference of what one
// object group does to the world.

#include <string>
#include <string_view>

#include "framework/world/relations.h"
#include "framework/world/world.h"

namespace rpd::world {

struct PickAndPlaceOptions {
  /// Height of the TCP above the object's base at the grip, as a fraction of the object's height.
  double grasp_height_fraction = 0.5;
  /// Clearance (metres) of the object's base above the highest top face on the way.
  double travel_clearance = 0.03;
  RelationOptions relations;
};

/// The outcome of a pick-and-place (an expected outcome, never an exception).
struct PickAndPlaceResult {
  bool ok = false;
  std::string reason;  // why it failed (empty when ok)
  RestingPlace place;  // where the object came to rest (when ok)
};

/// Moves movable object `object` so that its reference point ends at X_W_target (then lets it fall
/// onto whatever is below it there). The jaws align with the object's yaw. Fails (ok = false) when
/// the jaws cannot open wide enough, another object is found between the jaws, or nothing is below
/// the target. Throws rpd::DataError for an unknown or fixed object or when the manipulator already
/// holds something.
PickAndPlaceResult PickAndPlace(World& world, std::string_view object, const Pose& X_W_target,
                                const PickAndPlaceOptions& options = {});

}  // namespace rpd::world
