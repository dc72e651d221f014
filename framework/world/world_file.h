#pragma once

// World files: a strict YAML description of a World (format in framework/world/README.md).
//
//   types:                             # optional: shapes of types, for space(T, p)
//     cube: {box: [0.02, 0.02, 0.02]}
//   objects:
//     - {name: tray, type: tray, role: support, box: [0.24, 0.3, 0.01], position: [0.22, 0.16,
//     0.45]}
//     - name: case
//       type: case
//       role: container
//       box: [0.05, 0.13, 0.03]
//       position: [-0.07, 0.21, 0.52]
//       compartments:
//         - {name: shelf10, floor: [0, -0.035, 0.01], size: [0.036, 0.044, 0.02]}
//     - {name: cub1, type: cube, box: [0.02, 0.02, 0.02], at: shelf10}
//   manipulator: {position: [0.2, 0, 0.55], opening: 0.08}
//   places: [[0.225, 0.205, 0.46]]     # optional known places
//
// Reading is strict (core/yaml_archive.h): unknown keys, wrong types and missing required keys are
// ConfigErrors with file:line:col and key path; so are the semantic checks here (duplicate names,
// unknown compartment in `at`, non-positive sizes, both or neither of box/cylinder, ...).

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include <fmt/format.h>

#include "framework/core/yaml_archive.h"
#include "framework/world/world.h"

namespace rpd::world {

namespace internal {
/// "[a, b, c]" for messages.
std::string FormatVector(const Eigen::VectorXd& v);
/// True when every entry is finite and > 0.
bool AllPositive(const Eigen::VectorXd& v);
}  // namespace internal

/// `cylinder: {radius: r, height: h}` (metres).
struct CylinderConfig {
  double radius = 0.0;
  double height = 0.0;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("radius", &radius, core::Required{}, core::Doc{"metres"});
    a->Visit("height", &height, core::Required{}, core::Doc{"metres"});
    if (a->reading()) {
      if (!(radius > 0 && std::isfinite(radius))) {
        a->Fail("radius", fmt::format("expected a positive value; got {}", radius));
      }
      if (!(height > 0 && std::isfinite(height))) {
        a->Fail("height", fmt::format("expected a positive value; got {}", height));
      }
    }
  }
};

/// A shape: exactly one of `box` (full sizes x, y, z) or `cylinder`.
struct ShapeConfig {
  std::optional<Eigen::Vector3d> box;
  std::optional<CylinderConfig> cylinder;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("box", &box, core::Doc{"full sizes x, y, z in metres"});
    a->Visit("cylinder", &cylinder);
    if (a->reading()) CheckShape(a, box, cylinder);
  }

  /// The shape (box or cylinder).
  Shape ToShape() const;
  static ShapeConfig FromShape(const Shape& shape);

  /// Exactly one of box / cylinder; box sizes positive.
  template <class Archive>
  static void CheckShape(Archive* a, const std::optional<Eigen::Vector3d>& box,
                         const std::optional<CylinderConfig>& cylinder) {
    if (box && cylinder) a->Fail("cylinder", "expected either box or cylinder; got both");
    if (!box && !cylinder) a->Fail("box", "expected a shape (box or cylinder); got neither");
    if (box && !internal::AllPositive(*box)) {
      a->Fail("box", "expected positive sizes; got " + internal::FormatVector(*box));
    }
  }
};

/// A named compartment of a container (container frame: origin at its base centre).
struct CompartmentConfig {
  std::string name;
  std::string type = "compartment";
  Eigen::Vector3d floor = Eigen::Vector3d::Zero();  // bottom-face centre of the region
  Eigen::Vector3d size = Eigen::Vector3d::Zero();   // full x, y, height
  std::optional<Eigen::Vector3d> place;             // default: floor
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("name", &name, core::Required{});
    a->Visit("type", &type, core::Doc{"type(name, T) of the compartment"});
    a->Visit("floor", &floor, core::Required{},
             core::Doc{"bottom-face centre of the region in the container frame, metres"});
    a->Visit("size", &size, core::Required{}, core::Doc{"full x, y, height, metres"});
    a->Visit("place", &place,
             core::Doc{"where an object's reference point goes (container "
                       "frame); default floor"});
    if (a->reading()) {
      if (name.empty()) a->Fail("name", "expected a non-empty name; got ''");
      if (!internal::AllPositive(size)) {
        a->Fail("size", "expected positive sizes; got " + internal::FormatVector(size));
      }
    }
  }
};

/// A grid of slots (a pallet), expanded by MakeSlotGrid.
struct SlotGridConfig {
  int rows = 1;
  int cols = 1;
  Eigen::Vector2d pitch = Eigen::Vector2d::Zero();
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  std::string prefix = "slot";
  std::string type = "slot";
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rows", &rows, core::Required{}, core::Range{1, 1000});
    a->Visit("cols", &cols, core::Required{}, core::Range{1, 1000});
    a->Visit("pitch", &pitch, core::Required{}, core::Doc{"slot centre spacing x, y, metres"});
    a->Visit("first", &first, core::Required{},
             core::Doc{"floor centre of slot 1 (row 0, col 0) in the container "
                       "frame, metres"});
    a->Visit("size", &size, core::Required{}, core::Doc{"full x, y, height of a slot, metres"});
    a->Visit("prefix", &prefix, core::Doc{"slot k is named prefix + k"});
    a->Visit("type", &type);
    if (a->reading()) {
      if (!internal::AllPositive(size)) {
        a->Fail("size", "expected positive sizes; got " + internal::FormatVector(size));
      }
      if (!(pitch.minCoeff() >= 0.0)) {
        a->Fail("pitch", "expected non-negative values; got " + internal::FormatVector(pitch));
      }
      if (prefix.empty()) a->Fail("prefix", "expected a non-empty prefix; got ''");
    }
  }
  SlotGrid ToSlotGrid() const;
};

/// One object. Its shape is `box` or `cylinder` (ShapeConfig's keys, inline); its place is
/// `position` or `at` (a compartment name: its place point); its orientation `orientation` ([w, x,
/// y, z], unit) or `yaw` (radians about z) or neither (identity).
struct ObjectConfig {
  std::string name;
  std::string type;
  std::string role = "movable";
  std::optional<Eigen::Vector3d> box;
  std::optional<CylinderConfig> cylinder;
  std::optional<Eigen::Vector3d> position;
  std::optional<std::string> at;
  std::optional<Eigen::Vector4d> orientation;
  std::optional<double> yaw;
  std::optional<double> mass;
  std::vector<CompartmentConfig> compartments;
  std::optional<SlotGridConfig> slots;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("name", &name, core::Required{});
    a->Visit("type", &type, core::Required{}, core::Doc{"cube, cylinder, tray, case, pallet, ..."});
    a->Visit("role", &role, core::OneOf{{"movable", "support", "container"}});
    a->Visit("box", &box, core::Doc{"full sizes x, y, z in metres"});
    a->Visit("cylinder", &cylinder);
    a->Visit("position", &position, core::Doc{"reference point (base centre), metres"});
    a->Visit("at", &at, core::Doc{"a compartment or slot: the object stands at its place point"});
    a->Visit("orientation", &orientation, core::Doc{"unit quaternion [w, x, y, z]"});
    a->Visit("yaw", &yaw, core::Doc{"rotation about world z, radians"});
    a->Visit("mass", &mass, core::Range{1e-6, 1e4},
             core::Doc{"kg, movable objects (default: the simulator's, 0.05 kg)"});
    a->Visit("compartments", &compartments);
    a->Visit("slots", &slots);
    if (!a->reading()) return;
    if (name.empty()) a->Fail("name", "expected a non-empty name; got ''");
    if (type.empty()) a->Fail("type", "expected a non-empty type; got ''");
    ShapeConfig::CheckShape(a, box, cylinder);
    if (position && at) a->Fail("at", "expected either position or at; got both");
    if (!position && !at) a->Fail("position", "expected a place (position or at); got neither");
    if (orientation && yaw) a->Fail("yaw", "expected either orientation or yaw; got both");
    if (orientation && !(std::abs(orientation->norm() - 1.0) <= 1e-6)) {
      a->Fail("orientation",
              fmt::format("expected a unit quaternion [w, x, y, z]; got {} (norm {})",
                          internal::FormatVector(*orientation), orientation->norm()));
    }
    if (role != "container" && !compartments.empty()) {
      a->Fail("compartments", fmt::format("expected no compartments for role {}; got {}", role,
                                          compartments.size()));
    }
    if (role != "container" && slots) {
      a->Fail("slots", fmt::format("expected no slots for role {}; got a slot grid", role));
    }
  }
};

/// The gripper. Orientation as for objects; default Pose::ToolDown (tool z =
/// -world z).
struct ManipulatorConfig {
  Eigen::Vector3d position = Eigen::Vector3d(0.2, 0.0, 0.55);
  std::optional<Eigen::Vector4d> orientation;
  std::optional<double> yaw;
  double opening = 0.08;
  double max_opening = 0.08;
  std::optional<std::string> held;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("position", &position, core::Doc{"tool centre point, metres"});
    a->Visit("orientation", &orientation, core::Doc{"unit quaternion [w, x, y, z] of the tool"});
    a->Visit("yaw", &yaw, core::Doc{"tool pointing down, rotated about world z by yaw radians"});
    a->Visit("opening", &opening, core::Doc{"jaw opening, metres"});
    a->Visit("max_opening", &max_opening, core::Doc{"metres"});
    a->Visit("held", &held, core::Doc{"the gripped object"});
    if (!a->reading()) return;
    if (orientation && yaw) a->Fail("yaw", "expected either orientation or yaw; got both");
    if (orientation && !(std::abs(orientation->norm() - 1.0) <= 1e-6)) {
      a->Fail("orientation",
              fmt::format("expected a unit quaternion [w, x, y, z]; got {} (norm {})",
                          internal::FormatVector(*orientation), orientation->norm()));
    }
    if (!(max_opening > 0)) {
      a->Fail("max_opening", fmt::format("expected a positive value; got {}", max_opening));
    }
    if (!(opening >= 0 && opening <= max_opening)) {
      a->Fail("opening", fmt::format("expected a value in [0, {}]; got {}", max_opening, opening));
    }
  }
};

/// A whole world file.
struct WorldConfig {
  std::map<std::string, ShapeConfig> types;
  std::vector<ObjectConfig> objects;
  std::optional<ManipulatorConfig> manipulator;
  std::vector<Eigen::Vector3d> places;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("types", &types, core::Doc{"shapes of object types (for space)"});
    a->Visit("objects", &objects, core::Required{});
    a->Visit("manipulator", &manipulator);
    a->Visit("places", &places, core::Doc{"known places (metres) reported in space atoms"});
  }
};

/// Reads a world file. Throws rpd::IoError (unreadable), rpd::ParseError (YAML syntax) or
/// rpd::ConfigError (`file:line:col: key: expected ...; got ...`).
World LoadWorldFile(const std::string& path);
/// Reads world YAML text; `file_name` is used in messages.
World LoadWorldString(std::string_view text, std::string_view file_name = "<string>");
/// Writes `world` as YAML text (every object with its position; compartments and slot grids as
/// explicit compartments; all known places). LoadWorldString(SaveWorldString(w)) equals w.
std::string SaveWorldString(const World& world);
/// SaveWorldString to a file, atomically. Throws rpd::IoError.
void SaveWorldFile(const World& world, const std::string& path);

/// The config describing `world` (what SaveWorldString writes).
WorldConfig DescribeWorld(const World& world);

namespace internal {
/// Builds a World from a config read from `node` (a map) of `file` at key path `path` (empty at the
/// top); semantic errors are ConfigErrors located at the offending node.
World BuildWorld(const WorldConfig& config, const YAML::Node& node, std::string_view file,
                 std::string_view path);
/// Throws ConfigError "file:line:col: path: message" at `node` (or at the file when null).
[[noreturn]] void FailAt(const YAML::Node& node, std::string_view file, std::string_view path,
                         std::string_view message);
/// node[key] if node is a map holding key, else an undefined node.
YAML::Node Child(const YAML::Node& node, std::string_view key);
/// node[i] if node is a sequence longer than i, else an undefined node.
YAML::Node Element(const YAML::Node& node, size_t i);
}  // namespace internal

}  // namespace rpd::world
