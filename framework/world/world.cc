#include "framework/world/world.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::world {

std::string_view RoleName(ObjectRole role) {
  switch (role) {
    case ObjectRole::kMovable:
      return "movable";
    case ObjectRole::kSupport:
      return "support";
    case ObjectRole::kContainer:
      return "container";
  }
  return "movable";
}

std::optional<ObjectRole> ParseRole(std::string_view name) {
  if (name == "movable") return ObjectRole::kMovable;
  if (name == "support") return ObjectRole::kSupport;
  if (name == "container") return ObjectRole::kContainer;
  return std::nullopt;
}

std::vector<Compartment> MakeSlotGrid(const SlotGrid& grid) {
  std::vector<Compartment> slots;
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) {
      Compartment c;
      c.name = fmt::format("{}{}", grid.prefix, 1 + row * grid.cols + col);
      c.type = grid.type;
      c.floor_C = grid.first_C + Eigen::Vector3d(col * grid.pitch.x(), row * grid.pitch.y(), 0.0);
      c.size = grid.size;
      c.place_C = c.floor_C;
      slots.push_back(std::move(c));
    }
  }
  return slots;
}

Pose CompartmentRef::FloorPose() const {
  return Pose(container->X_WO * compartment->floor_C, container->X_WO.rotation);
}

Pose CompartmentRef::PlacePose() const {
  return Pose(container->X_WO * compartment->place_C, container->X_WO.rotation);
}

bool World::NameTaken(std::string_view name) const {
  for (const Object& o : objects_) {
    if (o.name == name) return true;
    for (const Compartment& c : o.compartments) {
      if (c.name == name) return true;
    }
  }
  return false;
}

void World::AddObject(Object object) {
  if (object.name.empty()) throw DataError("object: expected a non-empty name; got ''");
  if (NameTaken(object.name)) {
    throw DataError(fmt::format("object '{}': the name is already used", object.name));
  }
  if (object.type.empty()) {
    throw DataError(fmt::format("object '{}': expected a non-empty type; got ''", object.name));
  }
  if (const std::string problem = object.shape.Validate(); !problem.empty()) {
    throw DataError(fmt::format("object '{}': {}", object.name, problem));
  }
  const double norm = object.X_WO.rotation.norm();
  if (!(std::abs(norm - 1.0) <= 1e-6)) {
    throw DataError(
        fmt::format("object '{}': expected a unit quaternion; got norm {}", object.name, norm));
  }
  object.X_WO.rotation.normalize();
  if (!object.compartments.empty() && object.role != ObjectRole::kContainer) {
    throw DataError(fmt::format("object '{}': compartments need role container; got {}",
                                object.name, RoleName(object.role)));
  }
  std::set<std::string> own;
  for (const Compartment& c : object.compartments) {
    if (c.name.empty()) {
      throw DataError(
          fmt::format("object '{}': compartment: expected a non-empty name; got ''", object.name));
    }
    if (NameTaken(c.name) || c.name == object.name || !own.insert(c.name).second) {
      throw DataError(fmt::format("object '{}': compartment '{}': the name is already used",
                                  object.name, c.name));
    }
    if (!(c.size.x() > 0 && c.size.y() > 0 && c.size.z() > 0) || !c.size.allFinite()) {
      throw DataError(
          fmt::format("object '{}': compartment '{}': expected "
                      "positive sizes; got [{}, {}, {}]",
                      object.name, c.name, c.size.x(), c.size.y(), c.size.z()));
    }
  }
  if (object.movable() && !declared_types_.count(object.type)) {
    for (const Object& o : objects_) {
      if (o.movable() && o.type == object.type && !(o.shape == object.shape)) {
        throw DataError(fmt::format(
            "object '{}': type {} has shape {} (from "
            "object '{}'); got {} (declare the type's "
            "shape under types: to mix sizes)",
            object.name, object.type, o.shape.ToString(), o.name, object.shape.ToString()));
      }
    }
  }
  if (object.movable()) AddKnownPlace(object.X_WO.position);
  objects_.push_back(std::move(object));
}

void World::DeclareType(const std::string& type, const Shape& shape) {
  if (type.empty()) throw DataError("types: expected a non-empty type name; got ''");
  if (const std::string problem = shape.Validate(); !problem.empty()) {
    throw DataError(fmt::format("type {}: {}", type, problem));
  }
  declared_types_[type] = shape;
}

const Object* World::FindObject(std::string_view name) const {
  for (const Object& o : objects_) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

Object* World::FindMutable(std::string_view name) {
  for (Object& o : objects_) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

const Object& World::GetObject(std::string_view name) const {
  const Object* o = FindObject(name);
  if (o == nullptr) throw DataError(fmt::format("no object named '{}'", name));
  return *o;
}

std::optional<CompartmentRef> World::FindCompartment(std::string_view name) const {
  for (const Object& o : objects_) {
    for (const Compartment& c : o.compartments) {
      if (c.name == name) return CompartmentRef{&o, &c};
    }
  }
  return std::nullopt;
}

CompartmentRef World::GetCompartment(std::string_view name) const {
  const auto ref = FindCompartment(name);
  if (!ref) throw DataError(fmt::format("no compartment named '{}'", name));
  return *ref;
}

std::vector<CompartmentRef> World::Compartments() const {
  std::vector<CompartmentRef> all;
  for (const Object& o : objects_) {
    for (const Compartment& c : o.compartments) all.push_back(CompartmentRef{&o, &c});
  }
  return all;
}

std::optional<Shape> World::TypeShape(std::string_view type) const {
  if (const auto it = declared_types_.find(std::string(type)); it != declared_types_.end()) {
    return it->second;
  }
  for (const Object& o : objects_) {
    if (o.movable() && o.type == type) return o.shape;
  }
  return std::nullopt;
}

std::vector<std::string> World::MovableTypes() const {
  std::set<std::string> types;
  for (const auto& [type, shape] : declared_types_) types.insert(type);
  for (const Object& o : objects_) {
    if (o.movable()) types.insert(o.type);
  }
  return {types.begin(), types.end()};
}

void World::SetManipulator(const ManipulatorState& state) {
  if (!(state.max_opening > 0.0)) {
    throw DataError(
        fmt::format("manipulator: expected a positive max_opening; got {}", state.max_opening));
  }
  if (!(state.opening >= 0.0 && state.opening <= state.max_opening)) {
    throw DataError(fmt::format("manipulator: expected an opening in [0, {}]; got {}",
                                state.max_opening, state.opening));
  }
  if (state.held) {
    const Object* o = FindObject(*state.held);
    if (o == nullptr || !o->movable()) {
      throw DataError(
          fmt::format("manipulator: held: expected a movable object; got '{}'", *state.held));
    }
  }
  manipulator_ = state;
  manipulator_.X_WT.rotation.normalize();
  if (manipulator_.held) {
    FindMutable(*manipulator_.held)->X_WO = manipulator_.X_WT * manipulator_.X_TO;
  }
}

void World::SetToolPose(const Pose& X_WT) {
  manipulator_.X_WT = X_WT;
  manipulator_.X_WT.rotation.normalize();
  if (manipulator_.held) {
    FindMutable(*manipulator_.held)->X_WO = manipulator_.X_WT * manipulator_.X_TO;
  }
}

void World::SetOpening(double opening) {
  if (!(opening >= 0.0 && opening <= manipulator_.max_opening)) {
    throw DataError(fmt::format("manipulator: expected an opening in [0, {}]; got {}",
                                manipulator_.max_opening, opening));
  }
  manipulator_.opening = opening;
}

void World::MoveObject(std::string_view name, const Pose& X_WO) {
  Object* o = FindMutable(name);
  if (o == nullptr) throw DataError(fmt::format("no object named '{}'", name));
  if (!o->movable()) {
    throw DataError(
        fmt::format("object '{}' is a {} and cannot be moved", name, RoleName(o->role)));
  }
  if (manipulator_.held && *manipulator_.held == name) {
    throw DataError(fmt::format("object '{}' is held: move the manipulator instead", name));
  }
  o->X_WO = X_WO;
  o->X_WO.rotation.normalize();
  AddKnownPlace(X_WO.position);
}

void World::Attach(std::string_view name) {
  Object* o = FindMutable(name);
  if (o == nullptr) throw DataError(fmt::format("no object named '{}'", name));
  if (!o->movable()) {
    throw DataError(
        fmt::format("object '{}' is a {} and cannot be gripped", name, RoleName(o->role)));
  }
  if (manipulator_.held) {
    throw DataError(fmt::format("cannot grip '{}': the manipulator already holds '{}'", name,
                                *manipulator_.held));
  }
  AddKnownPlace(o->X_WO.position);
  manipulator_.held = std::string(name);
  manipulator_.X_TO = manipulator_.X_WT.Inverse() * o->X_WO;
}

std::string World::Detach() {
  if (!manipulator_.held) throw DataError("cannot ungrip: the manipulator holds nothing");
  std::string name = *manipulator_.held;
  manipulator_.held.reset();
  manipulator_.X_TO = Pose();
  return name;
}

void World::SetKnownPlaces(const std::vector<Eigen::Vector3d>& places_W) {
  known_places_.clear();
  for (const Eigen::Vector3d& p : places_W) AddKnownPlace(p);
}

void World::AddKnownPlace(const Eigen::Vector3d& p_W) {
  for (const Eigen::Vector3d& q : known_places_) {
    if ((q - p_W).norm() <= kPositionTolerance) return;
  }
  known_places_.push_back(p_W);
}

}  // namespace rpd::world
