// The TDNN kernels on AVX-512F (compiled with -mavx512f -mavx2 -mfma; called only when the CPU
// has AVX-512F). One V is one zmm register.

// GCC 12's AVX-512 headers initialize their undefined vectors from themselves (__m512 __Y = __Y),
// which -Wuninitialized reports at every inlined use
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop

#include <cstddef>
#include <cstdint>

#include "framework/analysis/tdnn_kernels.h"

namespace rpd::analysis::internal {
namespace {

struct V {
  __m512 v;
};

inline V Zero() { return {_mm512_setzero_ps()}; }
inline V Set1(float x) { return {_mm512_set1_ps(x)}; }
inline V Load(const float* p) { return {_mm512_loadu_ps(p)}; }
inline void Store(float* p, V a) { _mm512_storeu_ps(p, a.v); }
inline V Add(V a, V b) { return {_mm512_add_ps(a.v, b.v)}; }
inline V Sub(V a, V b) { return {_mm512_sub_ps(a.v, b.v)}; }
inline V Mul(V a, V b) { return {_mm512_mul_ps(a.v, b.v)}; }
inline V Div(V a, V b) { return {_mm512_div_ps(a.v, b.v)}; }
inline V Max(V a, V b) { return {_mm512_max_ps(a.v, b.v)}; }
inline V Min(V a, V b) { return {_mm512_min_ps(a.v, b.v)}; }
inline V Fma(V a, V b, V c) { return {_mm512_fmadd_ps(a.v, b.v, c.v)}; }
inline V Fnma(V a, V b, V c) { return {_mm512_fnmadd_ps(a.v, b.v, c.v)}; }
inline V Abs(V a) {
  return {_mm512_castsi512_ps(
      _mm512_and_si512(_mm512_castps_si512(a.v), _mm512_set1_epi32(0x7fffffff)))};
}
inline V CopySign(V magnitude, V sign) {
  const __m512i m =
      _mm512_and_si512(_mm512_castps_si512(magnitude.v), _mm512_set1_epi32(0x7fffffff));
  const __m512i s = _mm512_and_si512(_mm512_castps_si512(sign.v),
                                     _mm512_set1_epi32(static_cast<int>(0x80000000u)));
  return {_mm512_castsi512_ps(_mm512_or_si512(m, s))};
}
inline V SelectLess(V a, V b, V x, V y) {
  return {_mm512_mask_blend_ps(_mm512_cmp_ps_mask(a.v, b.v, _CMP_LT_OQ), y.v, x.v)};
}
inline V Round(V a) {
  return {_mm512_roundscale_ps(a.v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC)};
}
inline V Pow2(V n) {
  const __m512i e = _mm512_add_epi32(_mm512_cvtps_epi32(n.v), _mm512_set1_epi32(127));
  return {_mm512_castsi512_ps(_mm512_slli_epi32(e, 23))};
}
inline float Hsum(V a) {
  const __m256 lo = _mm512_castps512_ps256(a.v);
  const __m256 hi = _mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(a.v), 1));
  const __m256 s8 = _mm256_add_ps(lo, hi);
  const __m128 s4 = _mm_add_ps(_mm256_castps256_ps128(s8), _mm256_extractf128_ps(s8, 1));
  const __m128 s2 = _mm_add_ps(s4, _mm_movehl_ps(s4, s4));
  return _mm_cvtss_f32(_mm_add_ss(s2, _mm_shuffle_ps(s2, s2, 1)));
}

// 32 zmm registers: layer 1 keeps 4 x 5 accumulators, 4 frame vectors and 5 weights; the W1
// gradient 5 x 5 accumulators and 5 d1 vectors
constexpr int kTT = 4;
constexpr int kHB = 5;
constexpr int kHB2 = 5;

#include "framework/analysis/tdnn_kernel_body.h"

}  // namespace

const TdnnKernels& Avx512TdnnKernels() {
  static const TdnnKernels kernels{"avx512", &ScratchFloats, &LossAndGradient, &Forward};
  return kernels;
}

}  // namespace rpd::analysis::internal
