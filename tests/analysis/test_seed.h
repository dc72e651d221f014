#pragma once

// The seed of a random test: RPD_TEST_SEED from the environment, or `fallback`; printed.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace rpd::analysis::testing {

inline std::uint64_t TestSeed(std::uint64_t fallback) {
  const char* env = std::getenv("RPD_TEST_SEED");
  const std::uint64_t seed = env ? std::stoull(env) : fallback;
  std::printf("test seed: %llu (set RPD_TEST_SEED to change)\n",
              static_cast<unsigned long long>(seed));
  return seed;
}

}  // namespace rpd::analysis::testing
