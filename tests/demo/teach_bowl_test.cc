#include "framework/demo/teach_bowl.h"

#include <gtest/gtest.h>

namespace rpd::demo {
namespace {

TEST(TeachBowlTest, QuantizesToIntegerCountsAndClamps) {
  TeachBowlConfig bowl;
  const std::array<double, 6> c = QuantizeDeflection(bowl, {0.5, -0.0004, 2.0, -3.0, 0.0101, 0.0});
  EXPECT_EQ(c[0], 250.0);
  EXPECT_EQ(c[1], 0.0);
  EXPECT_FALSE(std::signbit(c[1]));  // no "-0" in files
  EXPECT_EQ(c[2], 500.0);
  EXPECT_EQ(c[3], -500.0);
  EXPECT_EQ(c[4], 5.0);
}

TEST(TeachBowlTest, DeadbandCommandsNothing) {
  TeachBowlConfig bowl;
  EXPECT_EQ(CommandedVelocity(bowl, {10, -10, 3, 0, 0, 0}), Eigen::Vector3d::Zero());
  const Eigen::Vector3d v = CommandedVelocity(bowl, {500, -11, 0, 400, 400, 400});
  EXPECT_DOUBLE_EQ(v.x(), bowl.max_linear_speed);
  EXPECT_LT(v.y(), 0.0);
  EXPECT_GT(v.y(), -1e-4);
  EXPECT_EQ(v.z(), 0.0);  // tilt axes command no translation
}

TEST(TeachBowlTest, DeflectionForSpeedInvertsTheResponseCurve) {
  TeachBowlConfig bowl;
  for (double v : {-0.12, -0.05, -0.004, 0.003, 0.02, 0.1}) {
    const double d = DeflectionForSpeed(bowl, v);
    const double counts = d * bowl.full_scale_counts;  // unquantized
    const double x =
        (std::abs(counts) - bowl.deadband_counts) / (bowl.full_scale_counts - bowl.deadband_counts);
    EXPECT_NEAR(std::copysign(bowl.max_linear_speed * std::pow(x, bowl.exponent), d), v, 1e-12);
  }
  EXPECT_EQ(DeflectionForSpeed(bowl, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(DeflectionForSpeed(bowl, 10.0), 1.0);  // saturates
}

TEST(TeachBowlTest, ConfigRejectsDeadbandAboveFullScale) {
  try {
    core::LoadYamlString<TeachBowlConfig>("full_scale_counts: 100\ndeadband_counts: 100\n",
                                          "b.yaml");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(
        e.what(),
        "b.yaml:2:18: deadband_counts: expected less than full_scale_counts (100); got 100");
  }
}

}  // namespace
}  // namespace rpd::demo
