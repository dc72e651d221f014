#include "framework/world/shape.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace rpd::world {
namespace {

// an upright footprint in the xy plane: a rectangle (centre, unit axes, half sizes) or a circle
struct Footprint {
  bool circle = false;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d u = Eigen::Vector2d::UnitX();
  Eigen::Vector2d v = Eigen::Vector2d::UnitY();
  Eigen::Vector2d half = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

Footprint RectangleAt(const Pose& X_WR, const Eigen::Vector2d& half) {
  Footprint f;
  const double yaw = YawOf(X_WR);
  f.centre = X_WR.position.head<2>();
  f.u = Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
  f.v = Eigen::Vector2d(-std::sin(yaw), std::cos(yaw));
  f.half = half;
  return f;
}

// the footprint of an upright shape, or of its bounding box for a tilted one
Footprint FootprintOf(const Shape& shape, const Pose& X_WO) {
  if (!IsUpright(X_WO)) {
    const Aabb box = ComputeAabb(shape, X_WO);
    Footprint f;
    f.centre = 0.5 * (box.min + box.max).head<2>();
    f.half = 0.5 * (box.max - box.min).head<2>();
    return f;
  }
  if (shape.kind == Shape::Kind::kCylinder) {
    Footprint f;
    f.circle = true;
    f.centre = X_WO.position.head<2>();
    f.radius = shape.radius;
    return f;
  }
  return RectangleAt(X_WO, 0.5 * shape.size.head<2>());
}

// separating-axis test of two rectangles: overlap deeper than margin along every axis
bool RectanglesOverlap(const Footprint& a, const Footprint& b, double margin) {
  const Eigen::Vector2d d = b.centre - a.centre;
  for (const Eigen::Vector2d& n : {a.u, a.v, b.u, b.v}) {
    const double ra = a.half.x() * std::abs(a.u.dot(n)) + a.half.y() * std::abs(a.v.dot(n));
    const double rb = b.half.x() * std::abs(b.u.dot(n)) + b.half.y() * std::abs(b.v.dot(n));
    if (std::abs(d.dot(n)) >= ra + rb - margin) return false;
  }
  return true;
}

bool CircleRectangleOverlap(const Footprint& c, const Footprint& r, double margin) {
  const Eigen::Vector2d d = c.centre - r.centre;
  const double qx = std::abs(d.dot(r.u));
  const double qy = std::abs(d.dot(r.v));
  if (qx <= r.half.x() && qy <= r.half.y()) {
    // centre inside the rectangle
    return c.radius + std::min(r.half.x() - qx, r.half.y() - qy) > margin;
  }
  const double dx = std::max(qx - r.half.x(), 0.0);
  const double dy = std::max(qy - r.half.y(), 0.0);
  return std::hypot(dx, dy) < c.radius - margin;
}

bool FootprintsOverlapImpl(const Footprint& a, const Footprint& b, double margin) {
  if (a.circle && b.circle) {
    return (a.centre - b.centre).norm() < a.radius + b.radius - margin;
  }
  if (a.circle) return CircleRectangleOverlap(a, b, margin);
  if (b.circle) return CircleRectangleOverlap(b, a, margin);
  return RectanglesOverlap(a, b, margin);
}

bool IntervalsOverlap(double a_lo, double a_hi, double b_lo, double b_hi, double margin) {
  return std::min(a_hi, b_hi) - std::max(a_lo, b_lo) > margin;
}

}  // namespace

Pose Pose::FromYaw(const Eigen::Vector3d& p, double yaw) {
  return Pose(p, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
}

Pose Pose::ToolDown(const Eigen::Vector3d& p, double yaw) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX());
  return Pose(p, q.normalized());
}

bool IsUpright(const Pose& X_WO, double tolerance) {
  return (X_WO.rotation * Eigen::Vector3d::UnitZ()).z() >= 1.0 - tolerance;
}

double YawOf(const Pose& X_WO) {
  const Eigen::Vector3d x = X_WO.rotation * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

Shape Shape::Box(double size_x, double size_y, double size_z) {
  Shape s;
  s.kind = Kind::kBox;
  s.size = Eigen::Vector3d(size_x, size_y, size_z);
  return s;
}

Shape Shape::Cylinder(double radius, double height) {
  Shape s;
  s.kind = Kind::kCylinder;
  s.radius = radius;
  s.height = height;
  return s;
}

std::string Shape::Validate() const {
  const auto good = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (kind == Kind::kBox) {
    if (good(size.x()) && good(size.y()) && good(size.z())) return "";
  } else if (good(radius) && good(height)) {
    return "";
  }
  return "expected positive sizes; got " + ToString();
}

std::string Shape::ToString() const {
  if (kind == Kind::kBox) return fmt::format("box [{}, {}, {}]", size.x(), size.y(), size.z());
  return fmt::format("cylinder r {} h {}", radius, height);
}

bool Shape::operator==(const Shape& other) const {
  if (kind != other.kind) return false;
  if (kind == Kind::kBox) return size == other.size;
  return radius == other.radius && height == other.height;
}

Aabb ComputeAabb(const Shape& shape, const Pose& X_WO) {
  Aabb box;
  if (shape.kind == Shape::Kind::kBox) {
    const Eigen::Matrix3d R = X_WO.rotation.toRotationMatrix();
    // centre of the box in the world and its half extents along world axes
    const Eigen::Vector3d c = X_WO * Eigen::Vector3d(0, 0, 0.5 * shape.size.z());
    const Eigen::Vector3d e = R.cwiseAbs() * (0.5 * shape.size);
    box.min = c - e;
    box.max = c + e;
    return box;
  }
  const Eigen::Vector3d a = X_WO.rotation * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d c0 = X_WO.position;
  const Eigen::Vector3d c1 = X_WO.position + shape.height * a;
  Eigen::Vector3d e;
  for (int i = 0; i < 3; ++i) e[i] = shape.radius * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
  box.min = c0.cwiseMin(c1) - e;
  box.max = c0.cwiseMax(c1) + e;
  return box;
}

bool ContainsPoint(const Shape& shape, const Pose& X_WO, const Eigen::Vector3d& p_W, double depth) {
  const Eigen::Vector3d q = X_WO.Inverse() * p_W;
  if (shape.kind == Shape::Kind::kBox) {
    return std::abs(q.x()) <= 0.5 * shape.size.x() - depth &&
           std::abs(q.y()) <= 0.5 * shape.size.y() - depth && q.z() >= depth &&
           q.z() <= shape.size.z() - depth;
  }
  return std::hypot(q.x(), q.y()) <= shape.radius - depth && q.z() >= depth &&
         q.z() <= shape.height - depth;
}

namespace {
// The largest distance of a point of `shape` from its reference point (the base centre), in any
// orientation.
double ReachFromReference(const Shape& shape) {
  if (shape.kind == Shape::Kind::kCylinder) return std::hypot(shape.radius, shape.height);
  return std::sqrt(0.25 * shape.size.x() * shape.size.x() + 0.25 * shape.size.y() * shape.size.y() +
                   shape.size.z() * shape.size.z());
}
}  // namespace

bool ShapesOverlap(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB,
                   double margin) {
  // far apart: no point of one is within reach of the other (a cheap, exact-if-false test)
  const double reach = ReachFromReference(a) + ReachFromReference(b) + std::abs(margin);
  if ((X_WA.position - X_WB.position).squaredNorm() > reach * reach) return false;
  if (IsUpright(X_WA) && IsUpright(X_WB)) {
    const double za = X_WA.position.z();
    const double zb = X_WB.position.z();
    if (!IntervalsOverlap(za, za + a.Height(), zb, zb + b.Height(), margin)) return false;
    return FootprintsOverlapImpl(FootprintOf(a, X_WA), FootprintOf(b, X_WB), margin);
  }
  const Aabb ba = ComputeAabb(a, X_WA);
  const Aabb bb = ComputeAabb(b, X_WB);
  for (int i = 0; i < 3; ++i) {
    if (!IntervalsOverlap(ba.min[i], ba.max[i], bb.min[i], bb.max[i], margin)) return false;
  }
  return true;
}

bool FootprintsOverlap(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB,
                       double margin) {
  return FootprintsOverlapImpl(FootprintOf(a, X_WA), FootprintOf(b, X_WB), margin);
}

double WidthAlong(const Shape& shape, const Pose& X_WO, const Eigen::Vector3d& axis_W) {
  Eigen::Vector2d a = axis_W.head<2>();
  if (a.norm() == 0.0) return 0.0;
  a.normalize();
  const Footprint f = FootprintOf(shape, X_WO);
  if (f.circle) return 2.0 * f.radius;
  return 2.0 * (f.half.x() * std::abs(f.u.dot(a)) + f.half.y() * std::abs(f.v.dot(a)));
}

bool FootprintInsideRectangle(const Shape& shape, const Pose& X_WO, const Pose& X_WR,
                              const Eigen::Vector2d& half_xy, double tolerance) {
  const Footprint r = RectangleAt(X_WR, half_xy);
  const Footprint f = FootprintOf(shape, X_WO);
  const Eigen::Vector2d d = f.centre - r.centre;
  const double qx = d.dot(r.u);
  const double qy = d.dot(r.v);
  double ex = 0.0;  // the footprint's half extent along the rectangle's axes
  double ey = 0.0;
  if (f.circle) {
    ex = ey = f.radius;
  } else {
    ex = f.half.x() * std::abs(f.u.dot(r.u)) + f.half.y() * std::abs(f.v.dot(r.u));
    ey = f.half.x() * std::abs(f.u.dot(r.v)) + f.half.y() * std::abs(f.v.dot(r.v));
  }
  return std::abs(qx) + ex <= half_xy.x() + tolerance &&
         std::abs(qy) + ey <= half_xy.y() + tolerance;
}

bool PointOverFootprint(const Shape& shape, const Pose& X_WO, const Eigen::Vector3d& p_W,
                        double tolerance) {
  const Footprint f = FootprintOf(shape, X_WO);
  const Eigen::Vector2d d = p_W.head<2>() - f.centre;
  if (f.circle) return d.norm() <= f.radius + tolerance;
  return std::abs(d.dot(f.u)) <= f.half.x() + tolerance &&
         std::abs(d.dot(f.v)) <= f.half.y() + tolerance;
}

}  // namespace rpd::world
