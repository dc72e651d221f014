#pragma once

// Shared helpers of the robot tests: model paths, seeds from RPD_TEST_SEED, random configurations.

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

#include <Eigen/Core>

#include "framework/core/random.h"
#include "framework/robot/kinematic_chain.h"

namespace rpd::robot::testing {

inline std::string PumaUrdf() {
  return std::string(RPD_SOURCE_DIR) + "/robots/puma260/puma260.urdf";
}
inline std::string Arm4Urdf() {
  return std::string(RPD_SOURCE_DIR) + "/tests/data/robot/arm4.urdf";
}

/// The test seed: RPD_TEST_SEED if set, else `fallback`; printed so a failure can be replayed.
inline std::uint64_t TestSeed(std::uint64_t fallback) {
  std::uint64_t seed = fallback;
  if (const char* env = std::getenv("RPD_TEST_SEED")) seed = std::strtoull(env, nullptr, 10);
  std::cout << "RPD_TEST_SEED=" << seed << "\n";
  return seed;
}

/// A configuration drawn uniformly inside the limits (continuous joints: [-π, π]), shrunk by
/// `margin` at each end.
inline Eigen::VectorXd RandomConfiguration(const KinematicChain& chain, core::RandomGenerator& rng,
                                           double margin = 0.0) {
  Eigen::VectorXd q(chain.num_joints());
  for (int i = 0; i < chain.num_joints(); ++i) {
    const double lo = std::isfinite(chain.joint(i).lower) ? chain.joint(i).lower : -3.14159;
    const double hi = std::isfinite(chain.joint(i).upper) ? chain.joint(i).upper : 3.14159;
    q[i] = core::Uniform(rng, lo + margin, hi - margin);
  }
  return q;
}

}  // namespace rpd::robot::testing
