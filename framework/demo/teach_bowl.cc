#include "framework/demo/teach_bowl.h"

#include <algorithm>
#include <cmath>

namespace rpd::demo {

std::array<double, 6> QuantizeDeflection(const TeachBowlConfig& bowl,
                                         const std::array<double, 6>& deflection) {
  std::array<double, 6> counts{};
  for (int i = 0; i < 6; ++i) {
    const double d = std::clamp(deflection[i], -1.0, 1.0);
    // +0.0 turns a rounded -0 into 0, so files never show "-0"
    counts[i] = std::round(d * bowl.full_scale_counts) + 0.0;
  }
  return counts;
}

Eigen::Vector3d CommandedVelocity(const TeachBowlConfig& bowl,
                                  const std::array<double, 6>& counts) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  const double span = bowl.full_scale_counts - bowl.deadband_counts;
  for (int i = 0; i < 3; ++i) {
    const double c = std::abs(counts[i]);
    if (c <= bowl.deadband_counts) continue;
    const double x = std::min(1.0, (c - bowl.deadband_counts) / span);
    v[i] = std::copysign(bowl.max_linear_speed * std::pow(x, bowl.exponent), counts[i]);
  }
  return v;
}

double DeflectionForSpeed(const TeachBowlConfig& bowl, double v) {
  if (v == 0.0) return 0.0;
  const double x =
      std::pow(std::min(1.0, std::abs(v) / bowl.max_linear_speed), 1.0 / bowl.exponent);
  const double db = bowl.deadband_counts / bowl.full_scale_counts;
  return std::copysign(db + (1.0 - db) * x, v);
}

}  // namespace rpd::demo
