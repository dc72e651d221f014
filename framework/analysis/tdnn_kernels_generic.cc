// The portable TDNN kernels: C++ with the compilers' generic vector types (no intrinsics),
// compiled without instruction-set flags and with
// -ffp-contract=off, so a * b + c is a multiplication and an addition, each rounded, on every
// CPU. The lane sums and the reduction tree are those of the AVX2 and AVX-512 paths; only the
// fused rounding of their FMAs differs.

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "framework/analysis/tdnn_kernels.h"

namespace rpd::analysis::internal {
namespace {

// four 4-float vectors (GCC/Clang vector extensions: SSE2 on x86-64, NEON on AArch64, scalar
// code elsewhere); lanes 0-3 in q[0] and so on
typedef float F4 __attribute__((vector_size(16)));
typedef std::int32_t I4 __attribute__((vector_size(16)));

struct V {
  F4 q[4];
};

template <typename Fn>
inline V Map(Fn&& fn) {
  return {{fn(0), fn(1), fn(2), fn(3)}};
}

inline V Zero() {
  return Map([](int) { return F4{0, 0, 0, 0}; });
}
inline V Set1(float x) {
  return Map([x](int) { return F4{x, x, x, x}; });
}
inline V Load(const float* p) {
  return Map([p](int i) {
    F4 r;
    std::memcpy(&r, p + 4 * i, sizeof(r));
    return r;
  });
}
inline void Store(float* p, V a) { std::memcpy(p, a.q, sizeof(a.q)); }
inline V Add(V a, V b) {
  return Map([&](int i) { return a.q[i] + b.q[i]; });
}
inline V Sub(V a, V b) {
  return Map([&](int i) { return a.q[i] - b.q[i]; });
}
inline V Mul(V a, V b) {
  return Map([&](int i) { return a.q[i] * b.q[i]; });
}
inline V Div(V a, V b) {
  return Map([&](int i) { return a.q[i] / b.q[i]; });
}
inline V Max(V a, V b) {
  return Map([&](int i) { return a.q[i] > b.q[i] ? a.q[i] : b.q[i]; });
}
inline V Min(V a, V b) {
  return Map([&](int i) { return a.q[i] < b.q[i] ? a.q[i] : b.q[i]; });
}
// not fused: two roundings (this file is compiled with -ffp-contract=off)
inline V Fma(V a, V b, V c) {
  return Map([&](int i) { return a.q[i] * b.q[i] + c.q[i]; });
}
inline V Fnma(V a, V b, V c) {
  return Map([&](int i) { return c.q[i] - a.q[i] * b.q[i]; });
}
inline F4 Bits(I4 x) {
  F4 r;
  std::memcpy(&r, &x, sizeof(r));
  return r;
}
inline I4 Bits(F4 x) {
  I4 r;
  std::memcpy(&r, &x, sizeof(r));
  return r;
}
inline V Abs(V a) {
  return Map([&](int i) { return Bits(Bits(a.q[i]) & 0x7fffffff); });
}
inline V CopySign(V m, V s) {
  return Map([&](int i) {
    return Bits((Bits(m.q[i]) & 0x7fffffff) |
                (Bits(s.q[i]) & static_cast<std::int32_t>(0x80000000u)));
  });
}
inline V SelectLess(V a, V b, V x, V y) {
  return Map([&](int i) { return a.q[i] < b.q[i] ? x.q[i] : y.q[i]; });
}
// nearest, ties to even, for |a| < 2^22 (Exp's range): adding and subtracting 1.5 2^23 rounds in
// the default rounding mode
inline V Round(V a) {
  const F4 magic = {12582912.0f, 12582912.0f, 12582912.0f, 12582912.0f};
  return Map([&](int i) { return (a.q[i] + magic) - magic; });
}
inline V Pow2(V n) {
  return Map([&](int i) { return Bits((__builtin_convertvector(n.q[i], I4) + 127) << 23); });
}
inline float Hsum(V a) {
  const F4 s8a = a.q[0] + a.q[2], s8b = a.q[1] + a.q[3];  // lanes i + (i + 8)
  const F4 s4 = s8a + s8b;                                // (i) + (i + 4)
  const float s2a = s4[0] + s4[2], s2b = s4[1] + s4[3];
  return s2a + s2b;
}

// 16 xmm registers (SSE2): one tile x 2 hidden units on layer 1
constexpr int kTT = 1;
constexpr int kHB = 2;
constexpr int kHB2 = 1;

#include "framework/analysis/tdnn_kernel_body.h"

}  // namespace

const TdnnKernels& GenericTdnnKernels() {
  static const TdnnKernels kernels{"generic", &ScratchFloats, &LossAndGradient, &Forward};
  return kernels;
}

}  // namespace rpd::analysis::internal
