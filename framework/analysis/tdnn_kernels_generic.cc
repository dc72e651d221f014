// The portable TDNN kernels: plain C++ on 16-float arrays (the compiler vectorizes them for
// whatever the build targets), compiled without instruction-set flags and with
// -ffp-contract=off, so a * b + c is a multiplication and an addition, each rounded, on every
// CPU. The lane sums and the reduction tree are those of the AVX2 and AVX-512 paths; only the
// fused rounding of their FMAs differs.

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "framework/analysis/tdnn_kernels.h"

namespace rpd::analysis::internal {
namespace {

struct V {
  float v[kTdnnLanes];
};

template <typename Fn>
inline V Map(Fn&& fn) {
  V r;
  for (int i = 0; i < kTdnnLanes; ++i) r.v[i] = fn(i);
  return r;
}

inline V Zero() {
  return Map([](int) { return 0.0f; });
}
inline V Set1(float x) {
  return Map([x](int) { return x; });
}
inline V Load(const float* p) {
  return Map([p](int i) { return p[i]; });
}
inline void Store(float* p, V a) {
  for (int i = 0; i < kTdnnLanes; ++i) p[i] = a.v[i];
}
inline V Add(V a, V b) {
  return Map([&](int i) { return a.v[i] + b.v[i]; });
}
inline V Sub(V a, V b) {
  return Map([&](int i) { return a.v[i] - b.v[i]; });
}
inline V Mul(V a, V b) {
  return Map([&](int i) { return a.v[i] * b.v[i]; });
}
inline V Div(V a, V b) {
  return Map([&](int i) { return a.v[i] / b.v[i]; });
}
inline V Max(V a, V b) {
  return Map([&](int i) { return a.v[i] > b.v[i] ? a.v[i] : b.v[i]; });
}
inline V Min(V a, V b) {
  return Map([&](int i) { return a.v[i] < b.v[i] ? a.v[i] : b.v[i]; });
}
inline V Fma(V a, V b, V c) {
  return Map([&](int i) { return a.v[i] * b.v[i] + c.v[i]; });
}
inline V Fnma(V a, V b, V c) {
  return Map([&](int i) { return c.v[i] - a.v[i] * b.v[i]; });
}
inline V Abs(V a) {
  return Map([&](int i) { return std::fabs(a.v[i]); });
}
inline V CopySign(V m, V s) {
  return Map([&](int i) { return std::copysign(m.v[i], s.v[i]); });
}
inline V SelectLess(V a, V b, V x, V y) {
  return Map([&](int i) { return a.v[i] < b.v[i] ? x.v[i] : y.v[i]; });
}
inline V Round(V a) {
  return Map([&](int i) { return std::nearbyint(a.v[i]); });
}
inline V Pow2(V n) {
  return Map([&](int i) {
    return std::bit_cast<float>(static_cast<std::uint32_t>(static_cast<int>(n.v[i]) + 127) << 23);
  });
}
inline float Hsum(V a) {
  float s8[8], s4[4];
  for (int i = 0; i < 8; ++i) s8[i] = a.v[i] + a.v[i + 8];
  for (int i = 0; i < 4; ++i) s4[i] = s8[i] + s8[i + 4];
  const float s2a = s4[0] + s4[2], s2b = s4[1] + s4[3];
  return s2a + s2b;
}

constexpr int kTT = 1;
constexpr int kHB = 4;
constexpr int kHB2 = 1;

#include "framework/analysis/tdnn_kernel_body.h"

}  // namespace

const TdnnKernels& GenericTdnnKernels() {
  static const TdnnKernels kernels{"generic", &ScratchFloats, &LossAndGradient, &Forward};
  return kernels;
}

}  // namespace rpd::analysis::internal
