#include "framework/core/random.h"

#include <cmath>
#include <numbers>

#include "framework/core/error.h"

namespace rpd::core {

namespace {
std::uint64_t SplitMix64Next(std::uint64_t& state) {
  state += 0x9e3779b97f4a7c15ULL;
  return SplitMix64Mix(state);
}
}  // namespace

std::uint64_t SplitMix64Mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

RandomGenerator::RandomGenerator(std::uint64_t seed) {
  std::uint64_t state = seed;
  for (auto& word : s_) word = SplitMix64Next(state);
}

RandomGenerator RandomGenerator::FromState(const std::array<std::uint64_t, 4>& state) {
  RPD_DEMAND(state[0] | state[1] | state[2] | state[3], "xoshiro256** state must not be all zero");
  RandomGenerator g;
  for (int i = 0; i < 4; ++i) g.s_[i] = state[i];
  return g;
}

void RandomGenerator::Jump() {
  static constexpr std::uint64_t kJump[] = {0x180ec6d33cfd0abaULL, 0xd5a61266f0c9392cULL,
                                            0xa9582618e03fc9aaULL, 0x39abdc4529b1661cULL};
  std::uint64_t t[4] = {0, 0, 0, 0};
  for (std::uint64_t word : kJump) {
    for (int b = 0; b < 64; ++b) {
      if (word & (std::uint64_t{1} << b)) {
        for (int k = 0; k < 4; ++k) t[k] ^= s_[k];
      }
      (*this)();
    }
  }
  for (int k = 0; k < 4; ++k) s_[k] = t[k];
}

std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t hash) {
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::uint64_t DeriveSeed(std::uint64_t seed, std::string_view key, std::string_view stream) {
  char seed_bytes[8];
  for (int i = 0; i < 8; ++i) seed_bytes[i] = static_cast<char>((seed >> (8 * i)) & 0xff);
  std::uint64_t h = Fnv1a64(std::string_view(seed_bytes, 8));
  h = Fnv1a64(key, h);
  h = Fnv1a64(std::string_view("\0", 1), h);
  h = Fnv1a64(stream, h);
  return SplitMix64Mix(h);
}

RandomGenerator DeriveStream(std::uint64_t seed, std::string_view key, std::string_view stream) {
  return RandomGenerator(DeriveSeed(seed, key, stream));
}

double Uniform01(RandomGenerator& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double Uniform(RandomGenerator& rng, double lo, double hi) {
  RPD_DEMAND(lo <= hi, "Uniform: lo must not exceed hi");
  return lo + (hi - lo) * Uniform01(rng);
}

std::int64_t UniformInt(RandomGenerator& rng, std::int64_t lo, std::int64_t hi) {
  RPD_DEMAND(lo <= hi, "UniformInt: lo must not exceed hi");
  const std::uint64_t range = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
  if (range == std::numeric_limits<std::uint64_t>::max()) return static_cast<std::int64_t>(rng());
  const std::uint64_t n = range + 1;
  // reject the top 2^64 mod n values so every residue is equally likely
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                              (std::numeric_limits<std::uint64_t>::max() % n + 1) % n;
  std::uint64_t x;
  do {
    x = rng();
  } while (x > limit);
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + x % n);
}

double Normal(RandomGenerator& rng, double mean, double stddev) {
  RPD_DEMAND(stddev >= 0.0, "Normal: stddev must be non-negative");
  const double u1 = 1.0 - Uniform01(rng);  // (0, 1]
  const double u2 = Uniform01(rng);
  const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  return mean + stddev * z;
}

namespace {
// standard normal restricted to [a, b] with 0 <= a < b (b may be +inf): Robert (1995)
double TruncatedStandardTail(RandomGenerator& rng, double a, double b) {
  if (b - a < 0.5) {
    // narrow: uniform proposal, accept with exp((a^2 - z^2) / 2) (the density's maximum is at a)
    for (;;) {
      const double z = Uniform(rng, a, b);
      if (Uniform01(rng) <= std::exp((a * a - z * z) / 2.0)) return z;
    }
  }
  const double alpha = (a + std::sqrt(a * a + 4.0)) / 2.0;
  for (;;) {
    const double z = a + Exponential(rng, alpha);
    if (z > b) continue;
    const double d = z - alpha;
    if (Uniform01(rng) <= std::exp(-d * d / 2.0)) return z;
  }
}

double TruncatedStandard(RandomGenerator& rng, double a, double b) {
  if (a >= 0.0) return TruncatedStandardTail(rng, a, b);
  if (b <= 0.0) return -TruncatedStandardTail(rng, -b, -a);
  // the interval contains the mode
  if (b - a < std::sqrt(2.0 * std::numbers::pi)) {
    for (;;) {
      const double z = Uniform(rng, a, b);
      if (Uniform01(rng) <= std::exp(-z * z / 2.0)) return z;
    }
  }
  for (;;) {
    const double z = Normal(rng, 0.0, 1.0);
    if (z >= a && z <= b) return z;
  }
}
}  // namespace

double TruncatedNormal(RandomGenerator& rng, double mean, double stddev, double lo, double hi) {
  RPD_DEMAND(lo <= hi, "TruncatedNormal: lo must not exceed hi");
  RPD_DEMAND(stddev >= 0.0, "TruncatedNormal: stddev must be non-negative");
  if (stddev == 0.0 || lo == hi) return std::min(std::max(mean, lo), hi);
  const double a = (lo - mean) / stddev;
  const double b = (hi - mean) / stddev;
  const double x = mean + stddev * TruncatedStandard(rng, a, b);
  return std::min(std::max(x, lo), hi);  // guard the last ulp
}

bool Bernoulli(RandomGenerator& rng, double p) {
  RPD_DEMAND(p >= 0.0 && p <= 1.0, "Bernoulli: p must lie in [0, 1]");
  return Uniform01(rng) < p;
}

double Exponential(RandomGenerator& rng, double rate) {
  RPD_DEMAND(rate > 0.0, "Exponential: rate must be positive");
  return -std::log(1.0 - Uniform01(rng)) / rate;
}

std::size_t Categorical(RandomGenerator& rng, const double* weights, std::size_t count) {
  RPD_DEMAND(count > 0, "Categorical: no weights");
  double total = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const double w = weights[i];
    RPD_DEMAND(w >= 0.0 && std::isfinite(w), "Categorical: weights must be finite and >= 0");
    total += w;
  }
  RPD_DEMAND(total > 0.0, "Categorical: weights sum to zero");
  const double target = Uniform01(rng) * total;
  double cumulative = 0.0;
  std::size_t last_positive = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (weights[i] <= 0.0) continue;
    last_positive = i;
    cumulative += weights[i];
    if (target < cumulative) return i;
  }
  return last_positive;  // rounding at the top end
}

}  // namespace rpd::core
