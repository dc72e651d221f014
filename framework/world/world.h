#pragma once

// The geometric world model: objects (movable parts, supports such as a tray, containers such as a
// case with named compartments or a pallet with a grid of slots), the manipulator's state, and the
// mutations that a forward trace or an execution applies to them. Relations (on, in, space, ...)
// are never stored: framework/world/relations.h computes them from this geometry.
//
// Frames and units: metres, world frame W = robot base frame, z up. An object's reference point is
// the centre of its bottom face (framework/world/shape.h); a compartment is a box-shaped region
// given in its container's frame C (whose origin is the container's base centre).

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "framework/world/shape.h"

namespace rpd::world {

/// The symbol naming the robot's gripper in relations: enclosed(O, manipulator).
inline constexpr std::string_view kManipulatorName = "manipulator";

/// What an object is for.
enum class ObjectRole {
  kMovable,    // a part the robot manipulates (cube, cylinder, ...)
  kSupport,    // a fixed surface things rest on (tray); solid
  kContainer,  // a fixed body with compartments (case: hollow where its compartments are;
               // pallet: a solid slab with slot regions on top)
};
/// "movable", "support", "container".
std::string_view RoleName(ObjectRole role);
/// The inverse of RoleName; nullopt for any other text.
std::optional<ObjectRole> ParseRole(std::string_view name);

/// A named region of a container that objects can be put in (a case's shelf, a pallet's slot). The
/// region is the box of full sizes `size` whose bottom-face centre is `floor_C` in the container's
/// frame; it is open at the top (objects may stick out above it).
struct Compartment {
  std::string name;
  std::string type = "compartment";                   // type(name, type): "shelf", "slot", ...
  Eigen::Vector3d floor_C = Eigen::Vector3d::Zero();  // metres, container frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();     // full x, y, height; metres
  Eigen::Vector3d place_C = Eigen::Vector3d::Zero();  // where an object's reference point goes

  bool operator==(const Compartment&) const = default;
};

/// A pallet-style grid of identical compartments (expanded into Compartments by MakeSlotGrid).
struct SlotGrid {
  int rows = 1;
  int cols = 1;
  Eigen::Vector2d pitch = Eigen::Vector2d::Zero();    // metres between slot centres (x, y)
  Eigen::Vector3d first_C = Eigen::Vector3d::Zero();  // floor centre of slot 1 (row 0, col 0)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();     // full x, y, height of each slot
  std::string prefix = "slot";                        // slot k is named prefix + k (1-based)
  std::string type = "slot";
};

/// Slots named prefix1 ... prefix(rows*cols), row-major: slot k = 1 + row * cols + col lies at
/// first_C + (col * pitch.x, row * pitch.y, 0); each slot's place point is its floor centre.
std::vector<Compartment> MakeSlotGrid(const SlotGrid& grid);

/// One object of the world.
struct Object {
  std::string name;
  std::string type;  // free text: cube, cylinder, tray, case, pallet, ...
  ObjectRole role = ObjectRole::kMovable;
  Shape shape;
  Pose X_WO;                              // reference point (base centre) and orientation
  std::vector<Compartment> compartments;  // containers only
  double mass = 0.0;  // kg, movable objects; 0: not given (the simulator then assumes its default)

  bool movable() const { return role == ObjectRole::kMovable; }
  /// Height of the top face above the world origin (upright objects), metres.
  double TopZ() const { return X_WO.position.z() + shape.Height(); }
};

/// The gripper: tool centre point pose, jaw opening and what it holds. The TCP is the point midway
/// between the two jaw pads; the jaws close along the tool frame's y axis (with Pose::ToolDown(p,
/// yaw) that is world -y rotated by yaw).
struct ManipulatorState {
  Pose X_WT = Pose::ToolDown(Eigen::Vector3d(0.2, 0.0, 0.55));
  double opening = 0.08;            // distance between the jaw pads, metres
  double max_opening = 0.08;        // metres
  std::optional<std::string> held;  // the gripped object
  Pose X_TO;                        // the held object's pose in the tool frame (set by Attach)

  /// The world direction along which the jaws close (unit, tool y axis).
  Eigen::Vector3d JawAxis() const { return X_WT.rotation * Eigen::Vector3d::UnitY(); }
  /// The horizontal direction across the jaw pads (unit, tool x axis).
  Eigen::Vector3d LateralAxis() const { return X_WT.rotation * Eigen::Vector3d::UnitX(); }
};

/// A compartment together with the container it belongs to.
struct CompartmentRef {
  const Object* container = nullptr;
  const Compartment* compartment = nullptr;

  /// Pose of the region's bottom-face centre in the world (the container's orientation).
  Pose FloorPose() const;
  /// Where an object's reference point goes when put in this compartment (container orientation).
  Pose PlacePose() const;
};

/// Positions closer than this (metres) are the same place (candidate places of `space`, places
/// recorded by the mutations). The language compares positions with the same 1 mm tolerance.
inline constexpr double kPositionTolerance = 0.001;

/// The world model. A value type: copy it to branch a forward trace.
class World {
 public:
  World() = default;

  /// Adds an object. Throws rpd::DataError when the name (or a compartment name) is empty or
  /// already used by an object or compartment, the shape's sizes are not positive, the quaternion
  /// is not unit (|q| - 1 > 1e-6; it is normalized otherwise), a non-container has compartments, a
  /// compartment's size is not positive, or a movable object of an undeclared type has a shape
  /// different from an earlier object of that type. A movable object's position is recorded as a
  /// known place.
  void AddObject(Object object);

  /// Declares the shape of a type (used by `space` instead of the shape of an object of that type).
  /// Throws rpd::DataError when the shape's sizes are not positive or the type is empty.
  void DeclareType(const std::string& type, const Shape& shape);

  const std::vector<Object>& objects() const { return objects_; }
  const std::map<std::string, Shape>& declared_types() const { return declared_types_; }

  /// nullptr when there is no object of that name.
  const Object* FindObject(std::string_view name) const;
  /// Throws rpd::DataError "no object named 'x'" when absent.
  const Object& GetObject(std::string_view name) const;

  /// The compartment (or slot) of that name; nullopt when absent.
  std::optional<CompartmentRef> FindCompartment(std::string_view name) const;
  /// Throws rpd::DataError "no compartment named 'x'" when absent.
  CompartmentRef GetCompartment(std::string_view name) const;
  /// Every compartment, containers in object order, compartments in declaration order.
  std::vector<CompartmentRef> Compartments() const;

  /// The shape an object of `type` has: the declared one, else that of the first object of the
  /// type; nullopt for an unknown type.
  std::optional<Shape> TypeShape(std::string_view type) const;
  /// Sorted, unique: declared types and the types of movable objects (the types `space` is reported
  /// for).
  std::vector<std::string> MovableTypes() const;

  const ManipulatorState& manipulator() const { return manipulator_; }
  /// Replaces the manipulator state. Throws rpd::DataError when the opening is negative or above
  /// max_opening, or `held` names no movable object.
  void SetManipulator(const ManipulatorState& state);
  /// Moves the TCP (the held object moves with it, keeping its pose in the tool frame).
  void SetToolPose(const Pose& X_WT);
  /// Sets the jaw opening (metres). Throws rpd::DataError outside [0, max_opening].
  void SetOpening(double opening);

  /// Puts a movable object at rest at pose X_WO and records X_WO's position as a known place.
  /// Throws rpd::DataError when the object is unknown, not movable, or held.
  void MoveObject(std::string_view name, const Pose& X_WO);

  /// Grip: the object becomes held; its pose relative to the tool is kept until Detach. Records the
  /// object's position as a known place (the place it is taken from). Does not check the geometry
  /// (use FindObjectAtTool first). Throws rpd::DataError when the object is unknown, not movable,
  /// or something is already held.
  void Attach(std::string_view name);
  /// Ungrip: the held object stays where it is (see DropObject to let it fall onto its support).
  /// Returns its name. Throws rpd::DataError when nothing is held.
  std::string Detach();

  /// Places where objects have rested (initial positions, places objects were gripped from or moved
  /// to, places added by hand), in the order first seen, without duplicates within
  /// kPositionTolerance. `space` atoms are reported for these (framework/world/relations.h).
  const std::vector<Eigen::Vector3d>& known_places() const { return known_places_; }
  /// Adds a known place (ignored when within kPositionTolerance of one already known).
  void AddKnownPlace(const Eigen::Vector3d& p_W);
  /// Replaces the known places (duplicates within kPositionTolerance are dropped).
  void SetKnownPlaces(const std::vector<Eigen::Vector3d>& places_W);

 private:
  Object* FindMutable(std::string_view name);
  bool NameTaken(std::string_view name) const;

  std::vector<Object> objects_;
  std::map<std::string, Shape> declared_types_;
  ManipulatorState manipulator_;
  std::vector<Eigen::Vector3d> known_places_;
};

}  // namespace rpd::world
