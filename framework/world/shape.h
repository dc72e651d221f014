#pragma once

// Poses, shapes and the geometric primitives of the world model.
//
// Conventions (DESIGN.md section 3, framework/world/README.md):
//  - metres, world frame W = robot base frame, z up;
//  - a Pose is a position plus a unit quaternion;
//  - every shape's frame O has its origin at the centre of the shape's BOTTOM face (the "base
//    centre") with z along the shape's axis: an object resting on a surface at height h has its
//    reference point at z = h, whatever its own height (the seed prints every tray object at
//    z = 460 mm and every compartment object at z = 530 mm);
//  - a box is given by its FULL edge lengths (size x, y, z), a cylinder by radius and height.
//
// The overlap test is exact for upright shapes (axis parallel to world z, any yaw): it is a
// separating-axis test of the two footprints (rectangles and circles) plus a test of the two height
// intervals. For a tilted shape it falls back to the shapes' world axis-aligned bounding boxes,
// which is conservative: it never misses an overlap but may report one that is not there. Touching
// is not overlapping: the shapes must interpenetrate by more than `margin` (default
// kContactTolerance) on every axis.

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rpd::world {

/// Interpenetration (metres) below which two shapes touch rather than overlap.
inline constexpr double kContactTolerance = 1e-4;

/// A rigid transform: position (metres) and unit quaternion. X_AB maps B coordinates into A.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();

  Pose() = default;
  explicit Pose(const Eigen::Vector3d& p,
                const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity())
      : position(p), rotation(q) {}

  /// A rotation about world z by `yaw` radians at position `p`.
  static Pose FromYaw(const Eigen::Vector3d& p, double yaw);
  /// The tool pointing straight down (tool z = -world z), jaws closing along world y rotated by
  /// `yaw` radians about world z; at TCP position `p`.
  static Pose ToolDown(const Eigen::Vector3d& p, double yaw = 0.0);

  /// X_AB * p_B = p_A.
  Eigen::Vector3d operator*(const Eigen::Vector3d& p_B) const { return position + rotation * p_B; }
  /// X_AB * X_BC = X_AC.
  Pose operator*(const Pose& X_BC) const {
    return Pose(position + rotation * X_BC.position, (rotation * X_BC.rotation).normalized());
  }
  Pose Inverse() const {
    const Eigen::Quaterniond q_inv = rotation.conjugate();
    return Pose(-(q_inv * position), q_inv);
  }
};

/// True when the pose's z axis is parallel to world z within `tolerance` (on the cosine).
bool IsUpright(const Pose& X_WO, double tolerance = 1e-9);
/// The rotation angle about world z (radians, (-pi, pi]) of an upright pose; the heading of the x
/// axis projected on the xy plane otherwise.
double YawOf(const Pose& X_WO);

/// A box (full edge lengths) or an upright cylinder, in its own frame with the origin at the base
/// centre.
struct Shape {
  enum class Kind { kBox, kCylinder };
  Kind kind = Kind::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: full lengths x, y, z (metres)
  double radius = 0.0;                             // cylinder (metres)
  double height = 0.0;                             // cylinder (metres)

  /// Box with full edge lengths (metres). Sizes are not checked here (see Validate).
  static Shape Box(double size_x, double size_y, double size_z);
  static Shape Box(const Eigen::Vector3d& size) { return Box(size.x(), size.y(), size.z()); }
  /// Cylinder with radius and height (metres).
  static Shape Cylinder(double radius, double height);

  /// Height along the shape's own z axis (metres).
  double Height() const { return kind == Kind::kBox ? size.z() : height; }
  /// Empty when every size is finite and positive; otherwise what is wrong, such as "expected
  /// positive sizes; got box [0.02, 0, 0.02]".
  std::string Validate() const;
  /// "box [0.02, 0.02, 0.02]" or "cylinder r 0.009 h 0.04" (metres).
  std::string ToString() const;

  bool operator==(const Shape& other) const;
};

/// An axis-aligned box in the world frame.
struct Aabb {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

/// The world axis-aligned bounding box of `shape` at pose X_WO (exact for upright cylinders and for
/// boxes in any pose).
Aabb ComputeAabb(const Shape& shape, const Pose& X_WO);

/// True when the point lies inside the shape at least `depth` metres from its surface (depth 0:
/// inside or on the surface). Exact for any pose.
bool ContainsPoint(const Shape& shape, const Pose& X_WO, const Eigen::Vector3d& p_W,
                   double depth = 0.0);

/// True when the two shapes interpenetrate by more than `margin` metres (see the header comment:
/// exact for upright shapes, conservative bounding boxes otherwise).
bool ShapesOverlap(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB,
                   double margin = kContactTolerance);

/// The shape's extent along the horizontal unit direction `axis_W` (full width, metres) at pose
/// X_WO; for an upright shape exact, otherwise the bounding box's.
double WidthAlong(const Shape& shape, const Pose& X_WO, const Eigen::Vector3d& axis_W);

/// True when the horizontal footprint of the upright shape at X_WO lies inside the rectangle of
/// half sizes `half_xy` (metres) at the upright pose X_WR, enlarged by `tolerance` metres on every
/// side. Tilted shapes are tested with their bounding box.
bool FootprintInsideRectangle(const Shape& shape, const Pose& X_WO, const Pose& X_WR,
                              const Eigen::Vector2d& half_xy, double tolerance);

/// True when the horizontal point (x, y of p_W) lies on the top face's footprint of the shape at
/// X_WO, enlarged by `tolerance` metres.
bool PointOverFootprint(const Shape& shape, const Pose& X_WO, const Eigen::Vector3d& p_W,
                        double tolerance);

/// True when the horizontal footprints of the two shapes interpenetrate by more than `margin`.
bool FootprintsOverlap(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB,
                       double margin = kContactTolerance);

}  // namespace rpd::world
