// The baseline units of the UKF moments kernel: a quad of four scalars (every CPU; the
// reference) and a quad of two SSE2 registers (x86-64).
#include <cmath>

#include "ukf_moments.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace vtloc::mupf::ukf_kernel {
namespace {

struct ScalarQuad {
  double v[4];
  static ScalarQuad load(const double* p) { return {{p[0], p[1], p[2], p[3]}}; }
  static ScalarQuad loadu(const double* p) { return load(p); }
  static ScalarQuad set1(double x) { return {{x, x, x, x}}; }
  static ScalarQuad zero() { return set1(0.0); }
  void store(double* p) const {
    for (int l = 0; l < 4; ++l) p[l] = v[l];
  }
};
template <class F>
inline ScalarQuad each(ScalarQuad a, ScalarQuad b, F f) {
  return {{f(a.v[0], b.v[0]), f(a.v[1], b.v[1]), f(a.v[2], b.v[2]), f(a.v[3], b.v[3])}};
}
inline ScalarQuad add(ScalarQuad a, ScalarQuad b) {
  return each(a, b, [](double x, double y) { return x + y; });
}
inline ScalarQuad sub(ScalarQuad a, ScalarQuad b) {
  return each(a, b, [](double x, double y) { return x - y; });
}
inline ScalarQuad mul(ScalarQuad a, ScalarQuad b) {
  return each(a, b, [](double x, double y) { return x * y; });
}
inline ScalarQuad div(ScalarQuad a, ScalarQuad b) {
  return each(a, b, [](double x, double y) { return x / y; });
}
inline ScalarQuad sqrt(ScalarQuad a) {
  return {{std::sqrt(a.v[0]), std::sqrt(a.v[1]), std::sqrt(a.v[2]), std::sqrt(a.v[3])}};
}

#if defined(__SSE2__)
struct Sse2Quad {
  __m128d lo, hi;
  static Sse2Quad load(const double* p) { return {_mm_load_pd(p), _mm_load_pd(p + 2)}; }
  static Sse2Quad loadu(const double* p) { return {_mm_loadu_pd(p), _mm_loadu_pd(p + 2)}; }
  static Sse2Quad set1(double v) { return {_mm_set1_pd(v), _mm_set1_pd(v)}; }
  static Sse2Quad zero() { return {_mm_setzero_pd(), _mm_setzero_pd()}; }
  void store(double* p) const {
    _mm_store_pd(p, lo);
    _mm_store_pd(p + 2, hi);
  }
};
inline Sse2Quad add(Sse2Quad a, Sse2Quad b) {
  return {_mm_add_pd(a.lo, b.lo), _mm_add_pd(a.hi, b.hi)};
}
inline Sse2Quad sub(Sse2Quad a, Sse2Quad b) {
  return {_mm_sub_pd(a.lo, b.lo), _mm_sub_pd(a.hi, b.hi)};
}
inline Sse2Quad mul(Sse2Quad a, Sse2Quad b) {
  return {_mm_mul_pd(a.lo, b.lo), _mm_mul_pd(a.hi, b.hi)};
}
inline Sse2Quad div(Sse2Quad a, Sse2Quad b) {
  return {_mm_div_pd(a.lo, b.lo), _mm_div_pd(a.hi, b.hi)};
}
inline Sse2Quad sqrt(Sse2Quad a) { return {_mm_sqrt_pd(a.lo), _mm_sqrt_pd(a.hi)}; }
#endif

}  // namespace

void moments_portable(const MomentsInput& in, Moments& out) {
  MomentsKernel<ScalarQuad>::run(in, out);
}

#if defined(__SSE2__)
void moments_sse2(const MomentsInput& in, Moments& out) { MomentsKernel<Sse2Quad>::run(in, out); }
#else  // never called then (simd_level_available), but must link
void moments_sse2(const MomentsInput& in, Moments& out) { moments_portable(in, out); }
#endif

#if !defined(VTLOC_SIMD_AVX2)  // never called then (simd_level_available), but must link
void moments_avx2(const MomentsInput& in, Moments& out) { moments_portable(in, out); }
#endif

}  // namespace vtloc::mupf::ukf_kernel
