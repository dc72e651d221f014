#include "framework/world/world_file.h"

#include <map>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"

namespace rpd::world {
namespace internal {

std::string FormatVector(const Eigen::VectorXd& v) {
  std::vector<double> values(v.data(), v.data() + v.size());
  return fmt::format("[{}]", fmt::join(values, ", "));
}

bool AllPositive(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!(v[i] > 0.0 && std::isfinite(v[i]))) return false;
  }
  return true;
}

void FailAt(const YAML::Node& node, std::string_view file, std::string_view path,
            std::string_view message) {
  core::ThrowConfigErrorAt(file, node ? node.Mark() : YAML::Mark::null_mark(), path, message);
}

YAML::Node Child(const YAML::Node& node, std::string_view key) {
  if (!node || !node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node Element(const YAML::Node& node, size_t i) {
  if (!node || !node.IsSequence() || i >= node.size()) return YAML::Node(YAML::NodeType::Undefined);
  return node[i];
}

}  // namespace internal

namespace {

using internal::Child;
using internal::Element;
using internal::FailAt;

Eigen::Quaterniond ToQuaternion(const Eigen::Vector4d& wxyz) {
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized();
}

Eigen::Vector4d FromQuaternion(const Eigen::Quaterniond& q) {
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

std::vector<Compartment> CompartmentsOf(const ObjectConfig& c) {
  std::vector<Compartment> all;
  for (const CompartmentConfig& cc : c.compartments) {
    Compartment comp;
    comp.name = cc.name;
    comp.type = cc.type;
    comp.floor_C = cc.floor;
    comp.size = cc.size;
    comp.place_C = cc.place.value_or(cc.floor);
    all.push_back(std::move(comp));
  }
  if (c.slots) {
    for (Compartment& slot : MakeSlotGrid(c.slots->ToSlotGrid())) all.push_back(std::move(slot));
  }
  return all;
}

Eigen::Quaterniond OrientationOf(const std::optional<Eigen::Vector4d>& orientation,
                                 const std::optional<double>& yaw) {
  if (orientation) return ToQuaternion(*orientation);
  if (yaw) return Eigen::Quaterniond(Eigen::AngleAxisd(*yaw, Eigen::Vector3d::UnitZ()));
  return Eigen::Quaterniond::Identity();
}

std::string JoinKey(std::string_view path, std::string_view key) {
  return core::JoinKeyPath(path, key);
}

}  // namespace

Shape ShapeConfig::ToShape() const {
  if (box) return Shape::Box(*box);
  return Shape::Cylinder(cylinder->radius, cylinder->height);
}

ShapeConfig ShapeConfig::FromShape(const Shape& shape) {
  ShapeConfig c;
  if (shape.kind == Shape::Kind::kBox) {
    c.box = shape.size;
  } else {
    c.cylinder = CylinderConfig{shape.radius, shape.height};
  }
  return c;
}

SlotGrid SlotGridConfig::ToSlotGrid() const {
  SlotGrid g;
  g.rows = rows;
  g.cols = cols;
  g.pitch = pitch;
  g.first_C = first;
  g.size = size;
  g.prefix = prefix;
  g.type = type;
  return g;
}

namespace internal {

World BuildWorld(const WorldConfig& config, const YAML::Node& node, std::string_view file,
                 std::string_view path) {
  World world;
  const YAML::Node types_node = Child(node, "types");
  for (const auto& [type, shape] : config.types) {
    try {
      world.DeclareType(type, shape.ToShape());
    } catch (const DataError& e) {
      FailAt(Child(types_node, type), file, JoinKey(JoinKey(path, "types"), type), e.what());
    }
  }

  // names must be unique over objects and compartments; the place points of compartments are needed
  // to resolve `at` before the containers themselves are added
  const YAML::Node objects_node = Child(node, "objects");
  const std::string objects_path = JoinKey(path, "objects");
  std::map<std::string, std::string> first_use;  // name -> key path where it is defined
  std::map<std::string, Eigen::Vector3d> place_of;
  std::vector<std::vector<Compartment>> compartments(config.objects.size());
  const auto claim = [&](const std::string& name, const YAML::Node& at, const std::string& where) {
    const auto [it, fresh] = first_use.emplace(name, where);
    if (!fresh) {
      FailAt(
          at, file, where,
          fmt::format("expected a unique name; got '{}' (already used by {})", name, it->second));
    }
  };
  for (size_t i = 0; i < config.objects.size(); ++i) {
    const ObjectConfig& oc = config.objects[i];
    const YAML::Node on = Element(objects_node, i);
    const std::string op = fmt::format("{}[{}]", objects_path, i);
    claim(oc.name, Child(on, "name"), JoinKey(op, "name"));
    compartments[i] = CompartmentsOf(oc);
    const Pose X_WC(oc.position.value_or(Eigen::Vector3d::Zero()),
                    OrientationOf(oc.orientation, oc.yaw));
    const YAML::Node comps_node = Child(on, "compartments");
    for (size_t k = 0; k < compartments[i].size(); ++k) {
      const Compartment& c = compartments[i][k];
      const bool from_grid = k >= oc.compartments.size();
      const YAML::Node cn = from_grid ? Child(on, "slots") : Child(Element(comps_node, k), "name");
      const std::string cp =
          from_grid ? JoinKey(op, "slots")
                    : JoinKey(fmt::format("{}[{}]", JoinKey(op, "compartments"), k), "name");
      claim(c.name, cn, cp);
      place_of[c.name] = X_WC * c.place_C;
    }
    if (oc.at && oc.role != "movable") {
      FailAt(Child(on, "at"), file, JoinKey(op, "at"),
             fmt::format("expected position for role {}; got at '{}'", oc.role, *oc.at));
    }
  }

  for (size_t i = 0; i < config.objects.size(); ++i) {
    const ObjectConfig& oc = config.objects[i];
    const YAML::Node on = Element(objects_node, i);
    const std::string op = fmt::format("{}[{}]", objects_path, i);
    Object o;
    o.name = oc.name;
    o.type = oc.type;
    o.role = *ParseRole(oc.role);
    o.shape =
        oc.box ? Shape::Box(*oc.box) : Shape::Cylinder(oc.cylinder->radius, oc.cylinder->height);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    if (oc.position) {
      p = *oc.position;
    } else {
      const auto it = place_of.find(*oc.at);
      if (it == place_of.end()) {
        std::vector<std::string> names;
        for (const auto& [name, place] : place_of) names.push_back(name);
        FailAt(Child(on, "at"), file, JoinKey(op, "at"),
               fmt::format("expected a compartment or slot name (one of [{}]); got '{}'",
                           fmt::join(names, ", "), *oc.at));
      }
      p = it->second;
    }
    o.X_WO = Pose(p, OrientationOf(oc.orientation, oc.yaw));
    o.compartments = compartments[i];
    if (oc.mass) {
      if (oc.role != "movable") {
        FailAt(
            Child(on, "mass"), file, JoinKey(op, "mass"),
            fmt::format("expected no mass for role {} (only movable objects are carried); got {}",
                        oc.role, *oc.mass));
      }
      o.mass = *oc.mass;
    }
    try {
      world.AddObject(std::move(o));
    } catch (const DataError& e) {
      FailAt(on, file, op, e.what());
    }
  }

  if (config.manipulator) {
    const ManipulatorConfig& mc = *config.manipulator;
    const YAML::Node mn = Child(node, "manipulator");
    const std::string mp = JoinKey(path, "manipulator");
    ManipulatorState m;
    m.X_WT = mc.orientation ? Pose(mc.position, ToQuaternion(*mc.orientation))
                            : Pose::ToolDown(mc.position, mc.yaw.value_or(0.0));
    m.opening = mc.opening;
    m.max_opening = mc.max_opening;
    if (mc.held) {
      const Object* held = world.FindObject(*mc.held);
      if (held == nullptr || !held->movable()) {
        std::vector<std::string> names;
        for (const Object& o : world.objects()) {
          if (o.movable()) names.push_back(o.name);
        }
        FailAt(Child(mn, "held"), file, JoinKey(mp, "held"),
               fmt::format("expected a movable object (one of [{}]); got '{}'",
                           fmt::join(names, ", "), *mc.held));
      }
      m.held = *mc.held;
      m.X_TO = m.X_WT.Inverse() * held->X_WO;
    }
    try {
      world.SetManipulator(m);
    } catch (const DataError& e) {
      FailAt(mn, file, mp, e.what());
    }
  }
  // the known places: those listed, then the places of the movable objects at rest (a held
  // object's place is not a place it rests at)
  if (!config.places.empty()) {
    std::vector<Eigen::Vector3d> places = config.places;
    const auto& held = world.manipulator().held;
    for (const Object& o : world.objects()) {
      if (o.movable() && !(held && *held == o.name)) places.push_back(o.X_WO.position);
    }
    world.SetKnownPlaces(places);
  }
  return world;
}

}  // namespace internal

WorldConfig DescribeWorld(const World& world) {
  WorldConfig config;
  for (const auto& [type, shape] : world.declared_types()) {
    config.types[type] = ShapeConfig::FromShape(shape);
  }
  for (const Object& o : world.objects()) {
    ObjectConfig oc;
    oc.name = o.name;
    oc.type = o.type;
    oc.role = std::string(RoleName(o.role));
    const ShapeConfig sc = ShapeConfig::FromShape(o.shape);
    oc.box = sc.box;
    oc.cylinder = sc.cylinder;
    oc.position = o.X_WO.position;
    if (o.mass > 0.0) oc.mass = o.mass;
    if (!o.X_WO.rotation.coeffs().isApprox(Eigen::Quaterniond::Identity().coeffs(), 0.0)) {
      oc.orientation = FromQuaternion(o.X_WO.rotation);
    }
    for (const Compartment& c : o.compartments) {
      CompartmentConfig cc;
      cc.name = c.name;
      cc.type = c.type;
      cc.floor = c.floor_C;
      cc.size = c.size;
      if (c.place_C != c.floor_C) cc.place = c.place_C;
      oc.compartments.push_back(std::move(cc));
    }
    config.objects.push_back(std::move(oc));
  }
  const ManipulatorState& m = world.manipulator();
  ManipulatorConfig mc;
  mc.position = m.X_WT.position;
  mc.orientation = FromQuaternion(m.X_WT.rotation);
  mc.opening = m.opening;
  mc.max_opening = m.max_opening;
  mc.held = m.held;
  config.manipulator = mc;
  config.places = world.known_places();
  return config;
}

World LoadWorldString(std::string_view text, std::string_view file_name) {
  const YAML::Node root = core::ParseYaml(text, file_name);
  WorldConfig config;
  core::LoadYamlNode(root, file_name, "", &config);
  return internal::BuildWorld(config, root, file_name, "");
}

World LoadWorldFile(const std::string& path) { return LoadWorldString(core::ReadFile(path), path); }

std::string SaveWorldString(const World& world) {
  return core::SaveYamlString(DescribeWorld(world));
}

void SaveWorldFile(const World& world, const std::string& path) {
  core::WriteFileAtomically(path, SaveWorldString(world));
}

}  // namespace rpd::world
