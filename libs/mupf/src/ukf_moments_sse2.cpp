// The baseline unit of the UKF moments kernel: a quad is two SSE2 registers on x86-64, four
// scalars elsewhere.
#include "ukf_moments.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#else
#include <cmath>
#endif

namespace vtloc::mupf::ukf_kernel {
namespace {

#if defined(__SSE2__)
struct Quad {
  __m128d lo, hi;
  static Quad load(const double* p) { return {_mm_load_pd(p), _mm_load_pd(p + 2)}; }
  static Quad loadu(const double* p) { return {_mm_loadu_pd(p), _mm_loadu_pd(p + 2)}; }
  static Quad set1(double v) { return {_mm_set1_pd(v), _mm_set1_pd(v)}; }
  static Quad zero() { return {_mm_setzero_pd(), _mm_setzero_pd()}; }
  void store(double* p) const {
    _mm_store_pd(p, lo);
    _mm_store_pd(p + 2, hi);
  }
};
inline Quad add(Quad a, Quad b) { return {_mm_add_pd(a.lo, b.lo), _mm_add_pd(a.hi, b.hi)}; }
inline Quad sub(Quad a, Quad b) { return {_mm_sub_pd(a.lo, b.lo), _mm_sub_pd(a.hi, b.hi)}; }
inline Quad mul(Quad a, Quad b) { return {_mm_mul_pd(a.lo, b.lo), _mm_mul_pd(a.hi, b.hi)}; }
inline Quad div(Quad a, Quad b) { return {_mm_div_pd(a.lo, b.lo), _mm_div_pd(a.hi, b.hi)}; }
inline Quad sqrt(Quad a) { return {_mm_sqrt_pd(a.lo), _mm_sqrt_pd(a.hi)}; }
#else
struct Quad {
  double v[4];
  static Quad load(const double* p) { return {{p[0], p[1], p[2], p[3]}}; }
  static Quad loadu(const double* p) { return load(p); }
  static Quad set1(double x) { return {{x, x, x, x}}; }
  static Quad zero() { return set1(0.0); }
  void store(double* p) const {
    for (int l = 0; l < 4; ++l) p[l] = v[l];
  }
};
template <class F>
inline Quad each(Quad a, Quad b, F f) {
  return {{f(a.v[0], b.v[0]), f(a.v[1], b.v[1]), f(a.v[2], b.v[2]), f(a.v[3], b.v[3])}};
}
inline Quad add(Quad a, Quad b) {
  return each(a, b, [](double x, double y) { return x + y; });
}
inline Quad sub(Quad a, Quad b) {
  return each(a, b, [](double x, double y) { return x - y; });
}
inline Quad mul(Quad a, Quad b) {
  return each(a, b, [](double x, double y) { return x * y; });
}
inline Quad div(Quad a, Quad b) {
  return each(a, b, [](double x, double y) { return x / y; });
}
inline Quad sqrt(Quad a) {
  return {{std::sqrt(a.v[0]), std::sqrt(a.v[1]), std::sqrt(a.v[2]), std::sqrt(a.v[3])}};
}
#endif

}  // namespace

void moments_sse2(const MomentsInput& in, Moments& out) { MomentsKernel<Quad>::run(in, out); }

#if !defined(VTLOC_SIMD_AVX2)  // never called then (simd_level_available), but must link
void moments_avx2(const MomentsInput& in, Moments& out) { moments_sse2(in, out); }
#endif

}  // namespace vtloc::mupf::ukf_kernel
