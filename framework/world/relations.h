#pragma once

// Relations decided from geometry (DESIGN.md section 5) and the geometric queries behind them.
//
//   type(O, T)               every object and compartment (a compartment's `type`: shelf, slot,
//   ...) position(O, p)           movable objects: p = the reference point (base centre), metres
//   on(O1, O2)               O1 movable, O2 any other object (support, container body, or a movable
//                            object: stacking): O1's base lies within rest_tolerance of O2's top
//                            face and O1's reference point lies over O2's top footprint
//   in(O, C)                 O movable, C a compartment or slot: O's footprint lies inside C's
//                            (enlarged by containment_tolerance) and O's base lies between C's
//                            floor - rest_tolerance and C's top
//   space(T, p)              T a movable type, p a candidate place (CandidatePlaces): a shape of
//                            type T with its reference point at p (no rotation) would overlap no
//                            object (HasSpace)
//   enclosed(O, manipulator) O lies between the jaws (IsEnclosed); also while O is gripped
//   holds(manipulator, O)    O is the manipulator's held object
//
// Positions are compared with kPositionTolerance (1 mm). Relations assume upright objects (axis
// parallel to world z): tilted objects are judged by their world bounding boxes.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "framework/world/fact.h"
#include "framework/world/shape.h"
#include "framework/world/world.h"

namespace rpd::world {

/// Tolerances of the relations (metres). The defaults suit parts of 15-60 mm.
struct RelationOptions {
  /// on / in: the base may sit this far above or below the supporting surface.
  double rest_tolerance = 0.003;
  /// in: the footprint may exceed the compartment's footprint by this much on each side.
  double containment_tolerance = 0.002;
  /// Interpenetration below this is contact, not overlap (space, collisions).
  double contact_margin = kContactTolerance;
  /// enclosed: the object may be wider than the jaw opening by this much (pad compliance).
  double jaw_width_tolerance = 0.002;
  /// enclosed: largest distance of the object's axis from the TCP across the pads (tool x).
  double jaw_lateral_tolerance = 0.010;
  /// enclosed: the TCP may lie this far below the object's base or above its top.
  double jaw_vertical_tolerance = 0.005;
  /// FindObjectAtTool: when nothing is enclosed, the nearest object whose axis lies within this
  /// horizontal distance of the TCP (and whose height span contains the TCP) is taken.
  double find_tolerance = 0.02;
  /// Further places for which `space` atoms are reported (metres, world frame).
  std::vector<Eigen::Vector3d> extra_places;
};

/// True when movable object `o1` rests on the top face of object `o2` (see the header comment).
/// Throws rpd::DataError for unknown names.
bool IsOn(const World& world, std::string_view o1, std::string_view o2,
          const RelationOptions& options = {});

/// True when movable object `object` lies inside compartment `compartment`. Throws rpd::DataError
/// for unknown names.
bool IsIn(const World& world, std::string_view object, std::string_view compartment,
          const RelationOptions& options = {});

/// True when `shape` at pose X_WO lies inside the compartment's region (footprint within the
/// region's enlarged by containment_tolerance, base within rest_tolerance of the floor or higher
/// but below the region's top).
bool ShapeInCompartment(const Shape& shape, const Pose& X_WO, const CompartmentRef& compartment,
                        const RelationOptions& options = {});

/// True when the movable object lies between the jaws: its axis within jaw_lateral_tolerance of the
/// TCP across the pads, its width along the jaw axis (shifted by its offset from the TCP) within
/// the opening plus jaw_width_tolerance, and the TCP's height within the object's height span (+-
/// jaw_vertical_tolerance). The held object is always enclosed (the jaws are closed on it). Throws
/// rpd::DataError for an unknown name.
bool IsEnclosed(const World& world, std::string_view object, const RelationOptions& options = {});

/// True when `shape` at pose X_WO collides with object `other`: a movable object or support when
/// the shapes overlap; a container when the shape overlaps its body and does not lie within one of
/// its compartments (the body is hollow there: footprint inside, base not below the floor).
bool CollidesWith(const Shape& shape, const Pose& X_WO, const Object& other,
                  const RelationOptions& options = {});

/// next to (the place meaning next_to, issue 16): two objects on the same support whose footprints
/// do not overlap and lie at most this far apart horizontally (metres; FootprintGap).
inline constexpr double kNextToDistance = 0.05;

/// The horizontal gap between two footprints (metres, 0 when they overlap or touch): two cylinders
/// by their axes' distance minus both radii; any other pair by the world bounding boxes' x-y
/// rectangles (the distance between the rectangles).
double FootprintGap(const Shape& a, const Pose& X_a, const Shape& b, const Pose& X_b);

/// space(type, p): a shape of `type` with its reference point at p_W (identity orientation)
/// collides with no object (CollidesWith) except those named in `ignore`. Throws rpd::DataError for
/// a type whose shape the world does not know.
bool HasSpace(const World& world, std::string_view type, const Eigen::Vector3d& p_W,
              const RelationOptions& options = {}, std::span<const std::string> ignore = {});

/// Whether the regions of space(type_a, p_a) and space(type_b, p_b) overlap (the seed's
/// "intersection" of a freed and a required space): the two shapes at their places overlap by more
/// than options.contact_margin. Throws rpd::DataError for unknown types.
bool SpaceRegionsOverlap(const World& world, std::string_view type_a, const Eigen::Vector3d& p_a,
                         std::string_view type_b, const Eigen::Vector3d& p_b,
                         const RelationOptions& options = {});

/// The places `space` atoms are reported for, in this order, duplicates within kPositionTolerance
/// dropped: the positions of the movable objects that are not held (world order), the place point
/// of every compartment, the world's known places, options.extra_places.
std::vector<Eigen::Vector3d> CandidatePlaces(const World& world,
                                             const RelationOptions& options = {});

/// Every relation that holds, in a fixed order: per object in world order type, position, on, in
/// (after a container: the type of each of its compartments); then enclosed and holds; then
/// space(T, p) for T in World::MovableTypes() and p in CandidatePlaces.
std::vector<Fact> ExtractRelations(const World& world, const RelationOptions& options = {});

/// The object a grip at the current tool pose would take: among the enclosed movable objects the
/// one whose axis is closest to the TCP; if none is enclosed, the nearest movable object whose axis
/// lies within find_tolerance of the TCP horizontally and whose height span contains the TCP height
/// (+- jaw_vertical_tolerance). The held object is not a candidate. nullopt if none.
std::optional<std::string> FindObjectAtTool(const World& world,
                                            const RelationOptions& options = {});

/// Where an object lands when released with its reference point at X_WO and let fall straight down.
struct RestingPlace {
  std::string support;          // the object or compartment it lands on
  bool in_compartment = false;  // `support` is a compartment (or slot)
  Pose X_WO;                    // the object's pose at rest (same x, y and yaw, upright)
};

/// The highest surface under the object's footprint at X_WO that is not above its base by more than
/// rest_tolerance: the top face of any other object whose footprint overlaps (a container's top
/// unless the footprint lies inside one of its compartments, whose floor then counts, together with
/// the objects in it). nullopt when nothing is below. Throws rpd::DataError for an unknown or
/// non-movable object.
std::optional<RestingPlace> FindRestingPlace(const World& world, std::string_view object,
                                             const Pose& X_WO, const RelationOptions& options = {});

/// The same for any `shape` released at X_WO (the object named `ignore`, if any, is not a
/// surface): used to place objects that are not yet in the world.
std::optional<RestingPlace> FindSupportBelow(const World& world, const Shape& shape,
                                             const Pose& X_WO, const RelationOptions& options = {},
                                             std::string_view ignore = {});

/// A static surface that catches released objects, as a box (for a simulator that knows boxes
/// only): every fixed object (support or container) as its bounding box, and every compartment's
/// floor as a slab kFloorSlabThickness thick whose top face is the floor. A box's frame X_WC sits
/// at its centre with the object's orientation.
struct SurfaceBox {
  std::string name;      // the object or compartment
  Eigen::Vector3d size;  // full lengths, metres
  Pose X_WC;
};
inline constexpr double kFloorSlabThickness = 0.001;
/// The surfaces of the fixed objects of `world`, in object order (a container before its
/// compartments).
std::vector<SurfaceBox> FixedSurfaces(const World& world);

/// Lets a movable object that is not held fall onto its RestingPlace (World::MoveObject). Returns
/// the place, or nullopt (object unchanged) when nothing is below. Throws rpd::DataError for an
/// unknown, fixed or held object.
std::optional<RestingPlace> DropObject(World& world, std::string_view object,
                                       const RelationOptions& options = {});

}  // namespace rpd::world
