#include "framework/world/relations.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::world {
namespace {

double BottomZ(const Shape& shape, const Pose& X_WO) {
  if (IsUpright(X_WO)) return X_WO.position.z();
  return ComputeAabb(shape, X_WO).min.z();
}

double TopZ(const Shape& shape, const Pose& X_WO) {
  if (IsUpright(X_WO)) return X_WO.position.z() + shape.Height();
  return ComputeAabb(shape, X_WO).max.z();
}

// the horizontal centre of the shape (its axis for an upright one)
Eigen::Vector2d CentreXY(const Shape& shape, const Pose& X_WO) {
  if (IsUpright(X_WO)) return X_WO.position.head<2>();
  const Aabb box = ComputeAabb(shape, X_WO);
  return 0.5 * (box.min + box.max).head<2>();
}

Eigen::Vector3d Horizontal(const Eigen::Vector3d& v) {
  Eigen::Vector3d h(v.x(), v.y(), 0.0);
  const double n = h.norm();
  return n > 0 ? Eigen::Vector3d(h / n) : h;
}

const Object& GetMovable(const World& world, std::string_view name) {
  const Object& o = world.GetObject(name);
  if (!o.movable()) {
    throw DataError(
        fmt::format("object '{}' is a {}, not a movable object", name, RoleName(o.role)));
  }
  return o;
}

bool Ignored(std::span<const std::string> ignore, const std::string& name) {
  return std::find(ignore.begin(), ignore.end(), name) != ignore.end();
}

Shape GetTypeShape(const World& world, std::string_view type) {
  const auto shape = world.TypeShape(type);
  if (!shape) {
    throw DataError(fmt::format("space: no shape known for type '{}' (known: {})", type,
                                fmt::join(world.MovableTypes(), ", ")));
  }
  return *shape;
}

// horizontal distance of the object's axis from the TCP
double AxisDistance(const World& world, const Object& o) {
  const Eigen::Vector2d d = CentreXY(o.shape, o.X_WO) - world.manipulator().X_WT.position.head<2>();
  return d.norm();
}

Value Sym(std::string_view s) { return Value::Symbol(std::string(s)); }

}  // namespace

namespace {

// on(top, below) for two objects already looked up (ExtractRelations: no name lookups in its
// pair loop)
bool OnObject(const Object& top, const Object& below, const RelationOptions& options) {
  if (top.name == below.name) return false;
  const double gap = BottomZ(top.shape, top.X_WO) - TopZ(below.shape, below.X_WO);
  if (std::abs(gap) > options.rest_tolerance) return false;
  Eigen::Vector3d c;
  c << CentreXY(top.shape, top.X_WO), 0.0;
  return PointOverFootprint(below.shape, below.X_WO, c, 0.0);
}

}  // namespace

bool IsOn(const World& world, std::string_view o1, std::string_view o2,
          const RelationOptions& options) {
  return OnObject(GetMovable(world, o1), world.GetObject(o2), options);
}

bool ShapeInCompartment(const Shape& shape, const Pose& X_WO, const CompartmentRef& compartment,
                        const RelationOptions& options) {
  const Pose X_WF = compartment.FloorPose();
  const Eigen::Vector3d& size = compartment.compartment->size;
  if (!FootprintInsideRectangle(shape, X_WO, X_WF, 0.5 * size.head<2>(),
                                options.containment_tolerance)) {
    return false;
  }
  const double base = BottomZ(shape, X_WO);
  return base >= X_WF.position.z() - options.rest_tolerance && base < X_WF.position.z() + size.z();
}

bool IsIn(const World& world, std::string_view object, std::string_view compartment,
          const RelationOptions& options) {
  const Object& o = GetMovable(world, object);
  return ShapeInCompartment(o.shape, o.X_WO, world.GetCompartment(compartment), options);
}

bool IsEnclosed(const World& world, std::string_view object, const RelationOptions& options) {
  const Object& o = GetMovable(world, object);
  const ManipulatorState& m = world.manipulator();
  if (m.held && *m.held == o.name) return true;
  const Eigen::Vector3d jaw = Horizontal(m.JawAxis());
  const Eigen::Vector3d lateral = Horizontal(m.LateralAxis());
  Eigen::Vector3d d;
  d << CentreXY(o.shape, o.X_WO) - m.X_WT.position.head<2>(), 0.0;
  if (std::abs(d.dot(lateral)) > options.jaw_lateral_tolerance) return false;
  const double width = WidthAlong(o.shape, o.X_WO, jaw);
  if (std::abs(d.dot(jaw)) + 0.5 * width > 0.5 * m.opening + options.jaw_width_tolerance) {
    return false;
  }
  const double z = m.X_WT.position.z();
  return z >= BottomZ(o.shape, o.X_WO) - options.jaw_vertical_tolerance &&
         z <= TopZ(o.shape, o.X_WO) + options.jaw_vertical_tolerance;
}

bool CollidesWith(const Shape& shape, const Pose& X_WO, const Object& other,
                  const RelationOptions& options) {
  if (!ShapesOverlap(shape, X_WO, other.shape, other.X_WO, options.contact_margin)) return false;
  if (other.role != ObjectRole::kContainer) return true;
  // the body is hollow where the compartments are
  const double base = BottomZ(shape, X_WO);
  for (const Compartment& c : other.compartments) {
    const CompartmentRef ref{&other, &c};
    const Pose X_WF = ref.FloorPose();
    if (FootprintInsideRectangle(shape, X_WO, X_WF, 0.5 * c.size.head<2>(),
                                 options.containment_tolerance) &&
        base >= X_WF.position.z() - options.contact_margin) {
      return false;
    }
  }
  return true;
}

double FootprintGap(const Shape& a, const Pose& X_a, const Shape& b, const Pose& X_b) {
  if (a.kind == Shape::Kind::kCylinder && b.kind == Shape::Kind::kCylinder) {
    const double d = (X_a.position - X_b.position).head<2>().norm();
    return std::max(0.0, d - a.radius - b.radius);
  }
  const Aabb A = ComputeAabb(a, X_a);
  const Aabb B = ComputeAabb(b, X_b);
  const Eigen::Vector2d lo = A.min.head<2>().cwiseMax(B.min.head<2>());
  const Eigen::Vector2d hi = A.max.head<2>().cwiseMin(B.max.head<2>());
  return (lo - hi).cwiseMax(0.0).norm();
}

bool HasSpace(const World& world, std::string_view type, const Eigen::Vector3d& p_W,
              const RelationOptions& options, std::span<const std::string> ignore) {
  const Shape shape = GetTypeShape(world, type);
  const Pose X_WO(p_W);
  for (const Object& o : world.objects()) {
    if (Ignored(ignore, o.name)) continue;
    if (CollidesWith(shape, X_WO, o, options)) return false;
  }
  return true;
}

bool SpaceRegionsOverlap(const World& world, std::string_view type_a, const Eigen::Vector3d& p_a,
                         std::string_view type_b, const Eigen::Vector3d& p_b,
                         const RelationOptions& options) {
  return ShapesOverlap(GetTypeShape(world, type_a), Pose(p_a), GetTypeShape(world, type_b),
                       Pose(p_b), options.contact_margin);
}

std::vector<Eigen::Vector3d> CandidatePlaces(const World& world, const RelationOptions& options) {
  std::vector<Eigen::Vector3d> places;
  const auto add = [&](const Eigen::Vector3d& p) {
    for (const Eigen::Vector3d& q : places) {
      if ((q - p).norm() <= kPositionTolerance) return;
    }
    places.push_back(p);
  };
  const auto& held = world.manipulator().held;
  for (const Object& o : world.objects()) {
    if (o.movable() && !(held && *held == o.name)) add(o.X_WO.position);
  }
  for (const CompartmentRef& c : world.Compartments()) add(c.PlacePose().position);
  for (const Eigen::Vector3d& p : world.known_places()) add(p);
  for (const Eigen::Vector3d& p : options.extra_places) add(p);
  return places;
}

std::vector<Fact> ExtractRelations(const World& world, const RelationOptions& options) {
  std::vector<Fact> facts;
  const std::vector<CompartmentRef> compartments = world.Compartments();
  for (const Object& o : world.objects()) {
    facts.push_back(Fact{"type", {Sym(o.name), Sym(o.type)}});
    if (o.movable()) {
      facts.push_back(Fact{"position", {Sym(o.name), Value::Position(o.X_WO.position)}});
      for (const Object& other : world.objects()) {
        if (other.name != o.name && OnObject(o, other, options)) {
          facts.push_back(Fact{"on", {Sym(o.name), Sym(other.name)}});
        }
      }
      for (const CompartmentRef& c : compartments) {
        if (ShapeInCompartment(o.shape, o.X_WO, c, options)) {
          facts.push_back(Fact{"in", {Sym(o.name), Sym(c.compartment->name)}});
        }
      }
    }
    for (const Compartment& c : o.compartments) {
      facts.push_back(Fact{"type", {Sym(c.name), Sym(c.type)}});
    }
  }
  for (const Object& o : world.objects()) {
    if (o.movable() && IsEnclosed(world, o.name, options)) {
      facts.push_back(Fact{"enclosed", {Sym(o.name), Sym(kManipulatorName)}});
    }
  }
  if (const auto& held = world.manipulator().held) {
    facts.push_back(Fact{"holds", {Sym(kManipulatorName), Sym(*held)}});
  }
  const std::vector<Eigen::Vector3d> places = CandidatePlaces(world, options);
  for (const std::string& type : world.MovableTypes()) {
    for (const Eigen::Vector3d& p : places) {
      if (HasSpace(world, type, p, options)) {
        facts.push_back(Fact{"space", {Sym(type), Value::Position(p)}});
      }
    }
  }
  return facts;
}

std::optional<std::string> FindObjectAtTool(const World& world, const RelationOptions& options) {
  const auto& held = world.manipulator().held;
  const Object* best = nullptr;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const Object& o : world.objects()) {
    if (!o.movable() || (held && *held == o.name)) continue;
    if (!IsEnclosed(world, o.name, options)) continue;
    if (const double d = AxisDistance(world, o); d < best_distance) {
      best = &o;
      best_distance = d;
    }
  }
  if (best != nullptr) return best->name;
  const double z = world.manipulator().X_WT.position.z();
  for (const Object& o : world.objects()) {
    if (!o.movable() || (held && *held == o.name)) continue;
    if (z < BottomZ(o.shape, o.X_WO) - options.jaw_vertical_tolerance ||
        z > TopZ(o.shape, o.X_WO) + options.jaw_vertical_tolerance) {
      continue;
    }
    if (const double d = AxisDistance(world, o); d <= options.find_tolerance && d < best_distance) {
      best = &o;
      best_distance = d;
    }
  }
  if (best != nullptr) return best->name;
  return std::nullopt;
}

std::optional<RestingPlace> FindRestingPlace(const World& world, std::string_view object,
                                             const Pose& X_WO, const RelationOptions& options) {
  const Object& falling = GetMovable(world, object);
  return FindSupportBelow(world, falling.shape, X_WO, options, falling.name);
}

std::optional<RestingPlace> FindSupportBelow(const World& world, const Shape& shape,
                                             const Pose& X_WO, const RelationOptions& options,
                                             std::string_view ignore) {
  const auto& held = world.manipulator().held;
  const double base = BottomZ(shape, X_WO);
  const double limit = base + options.rest_tolerance;
  std::optional<RestingPlace> best;
  double best_z = -std::numeric_limits<double>::infinity();
  const auto consider = [&](double z, const std::string& name, bool compartment) {
    if (z <= limit && z > best_z) {
      best_z = z;
      best = RestingPlace{name, compartment, Pose()};
    }
  };
  for (const Object& o : world.objects()) {
    if (o.name == ignore || (held && *held == o.name)) continue;
    bool inside = false;
    for (const Compartment& c : o.compartments) {
      const CompartmentRef ref{&o, &c};
      const Pose X_WF = ref.FloorPose();
      if (FootprintInsideRectangle(shape, X_WO, X_WF, 0.5 * c.size.head<2>(),
                                   options.containment_tolerance)) {
        inside = true;
        consider(X_WF.position.z(), c.name, true);
      }
    }
    if (inside) continue;
    if (FootprintsOverlap(shape, X_WO, o.shape, o.X_WO, options.contact_margin)) {
      consider(TopZ(o.shape, o.X_WO), o.name, false);
    }
  }
  if (best) {
    best->X_WO =
        Pose::FromYaw(Eigen::Vector3d(X_WO.position.x(), X_WO.position.y(), best_z), YawOf(X_WO));
  }
  return best;
}

std::optional<RestingPlace> DropObject(World& world, std::string_view object,
                                       const RelationOptions& options) {
  const Object& o = GetMovable(world, object);
  if (world.manipulator().held && *world.manipulator().held == o.name) {
    throw DataError(fmt::format("cannot drop '{}': it is held", object));
  }
  auto place = FindRestingPlace(world, object, o.X_WO, options);
  if (place) world.MoveObject(object, place->X_WO);
  return place;
}

std::vector<SurfaceBox> FixedSurfaces(const World& world) {
  std::vector<SurfaceBox> out;
  for (const Object& o : world.objects()) {
    if (o.movable()) continue;
    const double h = o.shape.Height();
    const Eigen::Vector3d size = o.shape.kind == Shape::Kind::kBox
                                     ? o.shape.size
                                     : Eigen::Vector3d(2 * o.shape.radius, 2 * o.shape.radius, h);
    out.push_back({o.name, size, o.X_WO * Pose(Eigen::Vector3d(0, 0, 0.5 * h))});
    for (const Compartment& c : o.compartments) {
      const Pose floor = CompartmentRef{&o, &c}.FloorPose();
      out.push_back({c.name, Eigen::Vector3d(c.size.x(), c.size.y(), kFloorSlabThickness),
                     floor * Pose(Eigen::Vector3d(0, 0, -0.5 * kFloorSlabThickness))});
    }
  }
  return out;
}

}  // namespace rpd::world
