// The TDNN kernels on AVX2 + FMA (compiled with -mavx2 -mfma; called only when the CPU has both).
// One V is two ymm registers (lanes 0-7, 8-15), so the lane sums and the reduction tree are those
// of the AVX-512 path and the results are bit-identical to it.

#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "framework/analysis/tdnn_kernels.h"

namespace rpd::analysis::internal {
namespace {

struct V {
  __m256 lo, hi;
};

inline V Zero() { return {_mm256_setzero_ps(), _mm256_setzero_ps()}; }
inline V Set1(float x) { return {_mm256_set1_ps(x), _mm256_set1_ps(x)}; }
inline V Load(const float* p) { return {_mm256_loadu_ps(p), _mm256_loadu_ps(p + 8)}; }
inline void Store(float* p, V a) {
  _mm256_storeu_ps(p, a.lo);
  _mm256_storeu_ps(p + 8, a.hi);
}
inline V Add(V a, V b) { return {_mm256_add_ps(a.lo, b.lo), _mm256_add_ps(a.hi, b.hi)}; }
inline V Sub(V a, V b) { return {_mm256_sub_ps(a.lo, b.lo), _mm256_sub_ps(a.hi, b.hi)}; }
inline V Mul(V a, V b) { return {_mm256_mul_ps(a.lo, b.lo), _mm256_mul_ps(a.hi, b.hi)}; }
inline V Div(V a, V b) { return {_mm256_div_ps(a.lo, b.lo), _mm256_div_ps(a.hi, b.hi)}; }
inline V Max(V a, V b) { return {_mm256_max_ps(a.lo, b.lo), _mm256_max_ps(a.hi, b.hi)}; }
inline V Min(V a, V b) { return {_mm256_min_ps(a.lo, b.lo), _mm256_min_ps(a.hi, b.hi)}; }
inline V Fma(V a, V b, V c) {
  return {_mm256_fmadd_ps(a.lo, b.lo, c.lo), _mm256_fmadd_ps(a.hi, b.hi, c.hi)};
}
inline V Fnma(V a, V b, V c) {
  return {_mm256_fnmadd_ps(a.lo, b.lo, c.lo), _mm256_fnmadd_ps(a.hi, b.hi, c.hi)};
}
inline __m256 AbsHalf(__m256 a) {
  return _mm256_and_ps(a, _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff)));
}
inline V Abs(V a) { return {AbsHalf(a.lo), AbsHalf(a.hi)}; }
inline __m256 CopySignHalf(__m256 m, __m256 s) {
  const __m256 sign = _mm256_castsi256_ps(_mm256_set1_epi32(static_cast<int>(0x80000000u)));
  return _mm256_or_ps(AbsHalf(m), _mm256_and_ps(s, sign));
}
inline V CopySign(V m, V s) { return {CopySignHalf(m.lo, s.lo), CopySignHalf(m.hi, s.hi)}; }
inline V SelectLess(V a, V b, V x, V y) {
  return {_mm256_blendv_ps(y.lo, x.lo, _mm256_cmp_ps(a.lo, b.lo, _CMP_LT_OQ)),
          _mm256_blendv_ps(y.hi, x.hi, _mm256_cmp_ps(a.hi, b.hi, _CMP_LT_OQ))};
}
inline V Round(V a) {
  constexpr int kMode = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
  return {_mm256_round_ps(a.lo, kMode), _mm256_round_ps(a.hi, kMode)};
}
inline __m256 Pow2Half(__m256 n) {
  const __m256i e = _mm256_add_epi32(_mm256_cvtps_epi32(n), _mm256_set1_epi32(127));
  return _mm256_castsi256_ps(_mm256_slli_epi32(e, 23));
}
inline V Pow2(V n) { return {Pow2Half(n.lo), Pow2Half(n.hi)}; }
inline float Hsum(V a) {
  const __m256 s8 = _mm256_add_ps(a.lo, a.hi);
  const __m128 s4 = _mm_add_ps(_mm256_castps256_ps128(s8), _mm256_extractf128_ps(s8, 1));
  const __m128 s2 = _mm_add_ps(s4, _mm_movehl_ps(s4, s4));
  return _mm_cvtss_f32(_mm_add_ss(s2, _mm_shuffle_ps(s2, s2, 1)));
}

// 16 ymm registers: one tile x 5 hidden units (10 accumulators) on layer 1, one hidden unit x 5
// features (10 accumulators) for the W1 gradient
constexpr int kTT = 1;
constexpr int kHB = 5;
constexpr int kHB2 = 1;

#include "framework/analysis/tdnn_kernel_body.h"

}  // namespace

const TdnnKernels& Avx2TdnnKernels() {
  static const TdnnKernels kernels{"avx2", &ScratchFloats, &LossAndGradient, &Forward};
  return kernels;
}

}  // namespace rpd::analysis::internal
