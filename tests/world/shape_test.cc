#include "framework/world/shape.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "framework/core/random.h"

namespace rpd::world {
namespace {

std::uint64_t TestSeed() {
  const char* env = std::getenv("RPD_TEST_SEED");
  const std::uint64_t seed = env != nullptr ? std::strtoull(env, nullptr, 10) : 20261212;
  std::printf("RPD_TEST_SEED=%llu\n", static_cast<unsigned long long>(seed));
  return seed;
}

Shape RandomShape(core::RandomGenerator& rng) {
  if (core::Bernoulli(rng, 0.5)) {
    return Shape::Box(core::Uniform(rng, 0.008, 0.05), core::Uniform(rng, 0.008, 0.05),
                      core::Uniform(rng, 0.008, 0.05));
  }
  return Shape::Cylinder(core::Uniform(rng, 0.004, 0.025), core::Uniform(rng, 0.008, 0.05));
}

Pose RandomPose(core::RandomGenerator& rng, bool tilted) {
  const Eigen::Vector3d p(core::Uniform(rng, -0.03, 0.03), core::Uniform(rng, -0.03, 0.03),
                          core::Uniform(rng, -0.03, 0.03));
  const double yaw = core::Uniform(rng, -std::numbers::pi, std::numbers::pi);
  Pose X = Pose::FromYaw(p, yaw);
  if (tilted) {
    const Eigen::Vector3d axis =
        Eigen::Vector3d(core::Normal(rng, 0, 1), core::Normal(rng, 0, 1), 0).normalized();
    X.rotation = (Eigen::AngleAxisd(core::Uniform(rng, 0.05, 1.2), axis) * X.rotation).normalized();
  }
  return X;
}

// the shape shrunk by d on every side (same axis, base raised by d)
Shape Shrunk(const Shape& s, double d) {
  if (s.kind == Shape::Kind::kBox) return Shape::Box(s.size - Eigen::Vector3d::Constant(2 * d));
  return Shape::Cylinder(s.radius - d, s.height - 2 * d);
}
Pose Raised(const Pose& X, double d) { return Pose(X * Eigen::Vector3d(0, 0, d), X.rotation); }

// brute force over a regular grid covering both bounding boxes' intersection
struct GridResult {
  bool deep_common = false;  // a point at least `depth` inside both
  bool common = false;       // a point inside both
};
GridResult SampleGrid(const Shape& a, const Pose& X_A, const Shape& b, const Pose& X_B,
                      double spacing, double depth) {
  const Aabb ba = ComputeAabb(a, X_A);
  const Aabb bb = ComputeAabb(b, X_B);
  const Eigen::Vector3d lo = ba.min.cwiseMax(bb.min);
  const Eigen::Vector3d hi = ba.max.cwiseMin(bb.max);
  GridResult r;
  if ((hi - lo).minCoeff() < 0) return r;
  for (double x = lo.x(); x <= hi.x(); x += spacing) {
    for (double y = lo.y(); y <= hi.y(); y += spacing) {
      for (double z = lo.z(); z <= hi.z(); z += spacing) {
        const Eigen::Vector3d p(x, y, z);
        if (ContainsPoint(a, X_A, p) && ContainsPoint(b, X_B, p)) {
          r.common = true;
          if (ContainsPoint(a, X_A, p, depth) && ContainsPoint(b, X_B, p, depth)) {
            r.deep_common = true;
            return r;
          }
        }
      }
    }
  }
  return r;
}

TEST(WorldShapeTest, UprightOverlapMatchesPointSampling) {
  core::RandomGenerator rng(TestSeed());
  constexpr double kShrink = 0.002;
  // a ball of radius kShrink holds a point of any grid with spacing < 2 kShrink / sqrt(3)
  const double spacing = 2 * kShrink / std::sqrt(3.0) * 0.99;
  int overlapping = 0;
  int separate = 0;
  int deep = 0;
  int shrunk = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Shape a = RandomShape(rng);
    const Shape b = RandomShape(rng);
    const Pose X_A = RandomPose(rng, false);
    const Pose X_B = RandomPose(rng, false);
    const bool overlap = ShapesOverlap(a, X_A, b, X_B);
    ASSERT_EQ(overlap, ShapesOverlap(b, X_B, a, X_A)) << "trial " << trial;
    const GridResult grid = SampleGrid(a, X_A, b, X_B, spacing, kContactTolerance);
    // no missed overlap: a point deep inside both means overlap
    if (grid.deep_common) {
      ++deep;
      EXPECT_TRUE(overlap) << "trial " << trial << ": " << a.ToString() << " / " << b.ToString();
    }
    // no invented overlap: when even the shrunk shapes overlap, their intersection holds a ball
    // of radius kShrink and so a grid point
    if (overlap && ShapesOverlap(Shrunk(a, kShrink), Raised(X_A, kShrink), Shrunk(b, kShrink),
                                 Raised(X_B, kShrink))) {
      ++shrunk;
      EXPECT_TRUE(grid.common) << "trial " << trial << ": " << a.ToString() << " / "
                               << b.ToString();
    }
    // nothing in common at all: no overlap
    if (!grid.common && !overlap) ++separate;
    if (overlap) ++overlapping;
  }
  // the configurations exercise both outcomes
  EXPECT_GT(overlapping, 50);
  EXPECT_GT(separate, 50);
  EXPECT_GT(deep, 50);
  EXPECT_GT(shrunk, 50);
  std::printf("overlapping %d, separate %d, deep common point %d, shrunk overlap %d\n", overlapping,
              separate, deep, shrunk);
}

TEST(WorldShapeTest, TiltedFallbackNeverMissesAnOverlap) {
  core::RandomGenerator rng(TestSeed() + 1);
  const double spacing = 0.002;
  int overlapping = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Shape a = RandomShape(rng);
    const Shape b = RandomShape(rng);
    const Pose X_A = RandomPose(rng, true);
    const Pose X_B = RandomPose(rng, core::Bernoulli(rng, 0.5));
    const bool overlap = ShapesOverlap(a, X_A, b, X_B);
    if (SampleGrid(a, X_A, b, X_B, spacing, kContactTolerance).deep_common) {
      EXPECT_TRUE(overlap) << "trial " << trial;
    }
    overlapping += overlap;
  }
  EXPECT_GT(overlapping, 30);
}

TEST(WorldShapeTest, AabbBoundsEverySampledPoint) {
  core::RandomGenerator rng(TestSeed() + 2);
  for (int trial = 0; trial < 100; ++trial) {
    const Shape s = RandomShape(rng);
    const Pose X = RandomPose(rng, true);
    const Aabb box = ComputeAabb(s, X);
    // points of the shape's surface region: sample in the shape's frame
    for (int k = 0; k < 200; ++k) {
      Eigen::Vector3d q;
      if (s.kind == Shape::Kind::kBox) {
        q = Eigen::Vector3d(core::Uniform(rng, -0.5, 0.5) * s.size.x(),
                            core::Uniform(rng, -0.5, 0.5) * s.size.y(),
                            core::Uniform(rng, 0, 1) * s.size.z());
      } else {
        const double phi = core::Uniform(rng, 0, 2 * std::numbers::pi);
        q = Eigen::Vector3d(s.radius * std::cos(phi), s.radius * std::sin(phi),
                            core::Uniform(rng, 0, 1) * s.height);
      }
      const Eigen::Vector3d p = X * q;
      ASSERT_TRUE(ContainsPoint(s, X, p, -1e-12));
      EXPECT_TRUE((p.array() >= box.min.array() - 1e-12).all() &&
                  (p.array() <= box.max.array() + 1e-12).all());
    }
  }
}

TEST(WorldShapeTest, TouchingIsNotOverlapping) {
  const Shape cube = Shape::Box(0.02, 0.02, 0.02);
  const Shape cylinder = Shape::Cylinder(0.01, 0.04);
  // side by side, faces touching
  EXPECT_FALSE(
      ShapesOverlap(cube, Pose(Eigen::Vector3d(0, 0, 0)), cube, Pose(Eigen::Vector3d(0.02, 0, 0))));
  EXPECT_TRUE(ShapesOverlap(cube, Pose(Eigen::Vector3d(0, 0, 0)), cube,
                            Pose(Eigen::Vector3d(0.0195, 0, 0))));
  // stacked: base on top face
  EXPECT_FALSE(ShapesOverlap(cube, Pose(Eigen::Vector3d(0, 0, 0)), cylinder,
                             Pose(Eigen::Vector3d(0, 0, 0.02))));
  // cylinder against a cube's corner, diagonal distance just above the radius
  const double d = 0.01 + 0.0101 / std::sqrt(2.0);
  EXPECT_FALSE(
      ShapesOverlap(cube, Pose(Eigen::Vector3d::Zero()), cylinder, Pose(Eigen::Vector3d(d, d, 0))));
  EXPECT_TRUE(ShapesOverlap(cube, Pose(Eigen::Vector3d::Zero()), cylinder,
                            Pose(Eigen::Vector3d(0.012, 0.012, 0))));
  // a cube turned by 45 degrees reaches further along x
  EXPECT_TRUE(ShapesOverlap(Shape::Box(0.02, 0.02, 0.02),
                            Pose::FromYaw(Eigen::Vector3d::Zero(), std::numbers::pi / 4), cube,
                            Pose(Eigen::Vector3d(0.0235, 0, 0))));
}

TEST(WorldShapeTest, ValidateRejectsNonPositiveSizes) {
  EXPECT_EQ(Shape::Box(0.02, 0.02, 0.02).Validate(), "");
  EXPECT_EQ(Shape::Box(0.02, 0.0, 0.02).Validate(),
            "expected positive sizes; got box [0.02, 0, 0.02]");
  EXPECT_EQ(Shape::Cylinder(-0.01, 0.04).Validate(),
            "expected positive sizes; got cylinder r -0.01 h 0.04");
  EXPECT_NE(Shape::Cylinder(0.01, NAN).Validate(), "");
}

TEST(WorldShapeTest, FootprintHelpers) {
  const Shape cube = Shape::Box(0.02, 0.04, 0.02);
  const Pose X = Pose::FromYaw(Eigen::Vector3d(0.1, 0.2, 0.3), std::numbers::pi / 2);
  // turned by 90 degrees: 0.04 along world x
  EXPECT_NEAR(WidthAlong(cube, X, Eigen::Vector3d::UnitX()), 0.04, 1e-12);
  EXPECT_NEAR(WidthAlong(cube, X, Eigen::Vector3d::UnitY()), 0.02, 1e-12);
  EXPECT_NEAR(WidthAlong(Shape::Cylinder(0.01, 0.02), X, Eigen::Vector3d(1, 1, 0)), 0.02, 1e-12);
  EXPECT_TRUE(FootprintInsideRectangle(cube, X, Pose(Eigen::Vector3d(0.1, 0.2, 0)),
                                       Eigen::Vector2d(0.02, 0.01), 1e-9));
  EXPECT_FALSE(FootprintInsideRectangle(cube, X, Pose(Eigen::Vector3d(0.1, 0.2, 0)),
                                        Eigen::Vector2d(0.01, 0.02), 0.0));
  EXPECT_TRUE(PointOverFootprint(cube, X, Eigen::Vector3d(0.119, 0.2, 9), 0.0));
  EXPECT_FALSE(PointOverFootprint(cube, X, Eigen::Vector3d(0.1, 0.212, 9), 0.0));
}

TEST(WorldShapeTest, PoseAlgebra) {
  const Pose X_AB = Pose::FromYaw(Eigen::Vector3d(1, 2, 3), 0.7);
  const Pose X_BC = Pose::ToolDown(Eigen::Vector3d(-0.5, 0.25, 0.1), -0.3);
  const Eigen::Vector3d p_C(0.3, -0.2, 0.9);
  EXPECT_TRUE(((X_AB * X_BC) * p_C).isApprox(X_AB * (X_BC * p_C), 1e-12));
  EXPECT_TRUE((X_AB.Inverse() * (X_AB * p_C)).isApprox(p_C, 1e-12));
  // the tool points down and its jaw axis is horizontal
  EXPECT_TRUE(
      (X_BC.rotation * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_NEAR((X_BC.rotation * Eigen::Vector3d::UnitY()).z(), 0.0, 1e-12);
  EXPECT_NEAR(YawOf(X_AB), 0.7, 1e-12);
  EXPECT_TRUE(IsUpright(X_AB));
  EXPECT_FALSE(IsUpright(X_BC));
}

}  // namespace
}  // namespace rpd::world
