#pragma once

// (C++17-clean: also included by sources that include Simbody, whose headers need C++17.)
//
// Portable seeded randomness (DESIGN.md section 3). No global generator, no time seeds, and no
// std::*_distribution (their output differs between standard libraries): the generator and every
// distribution below are defined here, bit for bit.
//
// Generator: xoshiro256** 1.0 (Blackman & Vigna, 2018), 256-bit state, period 2^256 - 1. A 64-bit
// seed is expanded to the state with SplitMix64 (Steele, Lea & Flood, 2014), the seeding the
// algorithm's authors recommend.
//
// Streams: DeriveSeed(seed, key, stream) = SplitMix64-finalize(FNV-1a-64 over the bytes
//   seed (8 bytes, little endian) | key | 0x00 | stream).
// A trial's streams depend only on (experiment seed, trial key, stream name), never on the order
// in which trials run, the thread count, shard or process.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#if __cplusplus >= 202002L
#include <span>
#endif
#include <string_view>
#include <utility>
#include <vector>

namespace rpd::core {

/// xoshiro256** with SplitMix64 seeding. Satisfies UniformRandomBitGenerator.
class RandomGenerator {
 public:
  using result_type = std::uint64_t;

  /// Expands `seed` into the 256-bit state with SplitMix64.
  explicit RandomGenerator(std::uint64_t seed);

  /// A generator in the given raw state (not all zero); for reference-vector tests.
  static RandomGenerator FromState(const std::array<std::uint64_t, 4>& state);

  /// The next 64 random bits.
  std::uint64_t operator()() {
    const std::uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

  /// Advances the state by 2^128 steps (the algorithm's jump polynomial): non-overlapping
  /// sub-sequences.
  void Jump();

  static constexpr std::uint64_t min() { return 0; }
  static constexpr std::uint64_t max() { return std::numeric_limits<std::uint64_t>::max(); }

 private:
  RandomGenerator() = default;
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

/// SplitMix64's output function applied to `x` (a bijective 64-bit mixer).
std::uint64_t SplitMix64Mix(std::uint64_t x);

/// FNV-1a 64-bit hash of `bytes`, continuing from `hash` (default: the FNV offset basis).
std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t hash = 0xcbf29ce484222325ULL);

/// The seed of stream `stream` of item `key` under experiment seed `seed` (see the file comment).
std::uint64_t DeriveSeed(std::uint64_t seed, std::string_view key, std::string_view stream);

/// RandomGenerator(DeriveSeed(seed, key, stream)).
RandomGenerator DeriveStream(std::uint64_t seed, std::string_view key, std::string_view stream);

/// Uniform on [0, 1) with 53 random bits: (next() >> 11) * 2^-53.
double Uniform01(RandomGenerator& rng);

/// Uniform on [lo, hi): lo + (hi - lo) * Uniform01. Requires lo <= hi.
double Uniform(RandomGenerator& rng, double lo, double hi);

/// Uniform integer on [lo, hi] (both inclusive), unbiased (rejection of the top remainder).
std::int64_t UniformInt(RandomGenerator& rng, std::int64_t lo, std::int64_t hi);

/// Normal(mean, stddev) by the Box-Muller transform: two Uniform01 draws u1, u2 per value
/// (u1 mapped to (0, 1]), z = sqrt(-2 ln u1) cos(2 pi u2); the sine partner is discarded, so the
/// generator's state is the only state. Requires stddev >= 0.
double Normal(RandomGenerator& rng, double mean, double stddev);

/// Normal(mean, stddev) conditioned on [lo, hi] by exact rejection sampling (Robert 1995:
/// uniform proposals on narrow intervals, translated-exponential proposals in the tails, normal
/// proposals on wide intervals that contain the mean). Requires lo <= hi; lo and hi may be
/// infinite; stddev == 0 returns mean clamped to [lo, hi].
double TruncatedNormal(RandomGenerator& rng, double mean, double stddev, double lo, double hi);

/// true with probability p (Uniform01 < p). Requires 0 <= p <= 1.
bool Bernoulli(RandomGenerator& rng, double p);

/// Exponential with the given rate (mean 1/rate): -ln(1 - Uniform01) / rate. Requires rate > 0.
double Exponential(RandomGenerator& rng, double rate);

/// Index i with probability w[i] / sum(w): one Uniform01 draw scaled by the sum, then a linear
/// search of the cumulative sums. Requires non-negative weights with a positive sum.
std::size_t Categorical(RandomGenerator& rng, const double* weights, std::size_t count);
inline std::size_t Categorical(RandomGenerator& rng, const std::vector<double>& weights) {
  return Categorical(rng, weights.data(), weights.size());
}
#if __cplusplus >= 202002L
inline std::size_t Categorical(RandomGenerator& rng, std::span<const double> weights) {
  return Categorical(rng, weights.data(), weights.size());
}
#endif

/// Fisher-Yates shuffle of [first, last) (from the back, UniformInt(0, i) per position).
template <class RandomIt>
void Shuffle(RandomGenerator& rng, RandomIt first, RandomIt last) {
  for (auto i = static_cast<std::size_t>(last - first); i > 1; --i) {
    const auto j = static_cast<std::size_t>(UniformInt(rng, 0, static_cast<std::int64_t>(i - 1)));
    std::swap(first[i - 1], first[j]);
  }
}

/// The same over a whole vector.
template <typename T>
void Shuffle(RandomGenerator& rng, std::vector<T>& items) {
  Shuffle(rng, items.begin(), items.end());
}

}  // namespace rpd::core
