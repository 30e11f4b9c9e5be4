// The AVX2 unit of the UKF moments kernel (compiled with -mavx2 -mno-fma): a quad is one
// 256-bit register, with the baseline unit's operations lane by lane.
#include "ukf_moments.h"

#if defined(VTLOC_SIMD_AVX2)
#if !defined(__AVX2__) || defined(__FMA__)
#error "ukf_moments_avx2.cpp must be compiled with -mavx2 -mno-fma (see cmake/VtlocHelpers.cmake)"
#endif
#include <immintrin.h>

namespace vtloc::mupf::ukf_kernel {
namespace {

struct Quad {
  __m256d v;
  static Quad load(const double* p) { return {_mm256_load_pd(p)}; }
  static Quad loadu(const double* p) { return {_mm256_loadu_pd(p)}; }
  static Quad set1(double x) { return {_mm256_set1_pd(x)}; }
  static Quad zero() { return {_mm256_setzero_pd()}; }
  void store(double* p) const { _mm256_store_pd(p, v); }
};
inline Quad add(Quad a, Quad b) { return {_mm256_add_pd(a.v, b.v)}; }
inline Quad sub(Quad a, Quad b) { return {_mm256_sub_pd(a.v, b.v)}; }
inline Quad mul(Quad a, Quad b) { return {_mm256_mul_pd(a.v, b.v)}; }
inline Quad div(Quad a, Quad b) { return {_mm256_div_pd(a.v, b.v)}; }
inline Quad sqrt(Quad a) { return {_mm256_sqrt_pd(a.v)}; }

}  // namespace

void moments_avx2(const MomentsInput& in, Moments& out) { MomentsKernel<Quad>::run(in, out); }

}  // namespace vtloc::mupf::ukf_kernel
#endif
