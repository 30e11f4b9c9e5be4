// The AVX2 variant of the grid pose kernel, compiled with -mavx2 (and without FMA, so that it
// performs exactly the portable and SSE2 variants' operations): four points' coordinates and
// results in one 256-bit double register instead of two, two points' trilinear blends in one
// 256-bit float register, and the cell indices formed in vector registers. Called only when the CPU
// has AVX2.
#include "grid_kernel.h"

#if defined(VTLOC_SIMD_AVX2)
#if !defined(__AVX2__) || defined(__FMA__)
#error "grid_kernel_avx2.cpp must be compiled with -mavx2 -mno-fma (see cmake/VtlocHelpers.cmake)"
#endif
#include <immintrin.h>

namespace vtloc::geometry::grid_kernel {
namespace {

inline __m256 lerp(__m256 a, __m256 b, __m256 t) {
  return _mm256_add_ps(a, _mm256_mul_ps(t, _mm256_sub_ps(b, a)));
}

// (lo in the low half, hi in the high half)
inline __m256 pair(__m128 lo, __m128 hi) {
  return _mm256_insertf128_ps(_mm256_castps128_ps256(lo), hi, 1);
}

// (f_L × 4, f_L+1 × 4); L is a template argument because shuffles take immediates.
template <int L>
inline __m256 spread(__m128 f) {
  constexpr int lo = L * 0x55, hi = (L + 1) * 0x55;
  return pair(_mm_shuffle_ps(f, f, lo), _mm_shuffle_ps(f, f, hi));
}

// Points L and L+1 in one 256-bit register: the same blend as the SSE2 variant, lane by lane
// (x, then y, then z); points outside the grid (not set in `in`) get zeros, as there.
template <int L>
inline void blend_pair(const GridView& grid, const int offset[kLanes], const __m128 t[3],
                       __m128i in, float out[8]) {
  const std::size_t sx = 4, sy = 4 * grid.nx, sz = sy * grid.ny;
  const float* a = grid.nodes + offset[L];
  const float* b = grid.nodes + offset[L + 1];
  const auto at = [a, b](std::size_t o) { return pair(_mm_load_ps(a + o), _mm_load_ps(b + o)); };
  const __m256 tx = spread<L>(t[0]), ty = spread<L>(t[1]), tz = spread<L>(t[2]);
  const __m256 x00 = lerp(at(0), at(sx), tx);
  const __m256 x10 = lerp(at(sy), at(sy + sx), tx);
  const __m256 x01 = lerp(at(sz), at(sz + sx), tx);
  const __m256 x11 = lerp(at(sz + sy), at(sz + sy + sx), tx);
  const __m256 r = lerp(lerp(x00, x10, ty), lerp(x01, x11, ty), tz);
  _mm256_store_ps(out, _mm256_and_ps(r, spread<L>(_mm_castsi128_ps(in))));
}

struct Avx2Group {
  static unsigned run(const PoseMap& pm, const GridView& grid, const double* x, const double* y,
                      const double* z, double* hx, double* hy, double* hz, double* sq) {
    const __m256d px = _mm256_load_pd(x), py = _mm256_load_pd(y), pz = _mm256_load_pd(z);
    __m256d g[3];
    __m256d ok = _mm256_castsi256_pd(_mm256_set1_epi32(-1));
    for (int c = 0; c < 3; ++c) {
      g[c] =
          _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(pm.a[c][0]), px),
                                                    _mm256_mul_pd(_mm256_set1_pd(pm.a[c][1]), py)),
                                      _mm256_mul_pd(_mm256_set1_pd(pm.a[c][2]), pz)),
                        _mm256_set1_pd(pm.b[c]));
      ok = _mm256_and_pd(
          ok, _mm256_and_pd(_mm256_cmp_pd(g[c], _mm256_setzero_pd(), _CMP_GE_OQ),
                            _mm256_cmp_pd(g[c], _mm256_set1_pd(grid.gmax[c]), _CMP_LE_OQ)));
    }
    const unsigned inside = static_cast<unsigned>(_mm256_movemask_pd(ok));
    __m128i cell[3];
    __m128 t[3];
    for (int c = 0; c < 3; ++c) {
      cell[c] = _mm_min_epi32(_mm256_cvttpd_epi32(g[c]), _mm_set1_epi32(grid.lim[c]));
      t[c] = _mm256_cvtpd_ps(_mm256_sub_pd(g[c], _mm256_cvtepi32_pd(cell[c])));
    }
    // Float offsets of the cells' lowest nodes; 0 for outside points (their values are
    // discarded, but the loads must stay inside the grid). Indices fit in int32 (< 4e8 nodes).
    const __m128i index = _mm_add_epi32(
        _mm_mullo_epi32(
            _mm_add_epi32(_mm_mullo_epi32(cell[2], _mm_set1_epi32(int(grid.ny))), cell[1]),
            _mm_set1_epi32(int(grid.nx))),
        cell[0]);
    const __m128i lane_bits = _mm_setr_epi32(1, 2, 4, 8);
    const __m128i in =
        _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(int(inside)), lane_bits), lane_bits);
    alignas(16) int offset[kLanes];
    _mm_store_si128(reinterpret_cast<__m128i*>(offset),
                    _mm_slli_epi32(_mm_and_si128(index, in), 2));
    alignas(32) float v[kLanes][4];
    blend_pair<0>(grid, offset, t, in, v[0]);
    blend_pair<2>(grid, offset, t, in, v[2]);
    const Normalised nu =
        normalise(_mm_load_ps(v[0]), _mm_load_ps(v[1]), _mm_load_ps(v[2]), _mm_load_ps(v[3]));
    const __m256d dd = _mm256_cvtps_pd(nu.dist);
    _mm256_store_pd(sq, _mm256_mul_pd(dd, dd));
    const __m256d u[3] = {_mm256_cvtps_pd(nu.u[0]), _mm256_cvtps_pd(nu.u[1]),
                          _mm256_cvtps_pd(nu.u[2])};
    const __m256d p[3] = {px, py, pz};
    double* out[3] = {hx, hy, hz};
    for (int c = 0; c < 3; ++c) {
      const __m256d ru =
          _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(_mm256_set1_pd(pm.r[c][0]), u[0]),
                                      _mm256_mul_pd(_mm256_set1_pd(pm.r[c][1]), u[1])),
                        _mm256_mul_pd(_mm256_set1_pd(pm.r[c][2]), u[2]));
      _mm256_store_pd(out[c], _mm256_add_pd(p[c], ru));
    }
    return inside;
  }

  // x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3
  static void store_interleaved(const double* hx, const double* hy, const double* hz, double* o) {
    const __m256d x = _mm256_load_pd(hx), y = _mm256_load_pd(hy), z = _mm256_load_pd(hz);
    const __m256d a = _mm256_unpacklo_pd(x, y);      // x0 y0 | x2 y2
    const __m256d b = _mm256_shuffle_pd(z, x, 0xA);  // z0 x1 | z2 x3
    const __m256d c = _mm256_unpackhi_pd(y, z);      // y1 z1 | y3 z3
    _mm256_storeu_pd(o, _mm256_permute2f128_pd(a, b, 0x20));
    _mm256_storeu_pd(o + 4, _mm256_permute2f128_pd(c, a, 0x30));
    _mm256_storeu_pd(o + 8, _mm256_permute2f128_pd(b, c, 0x31));
  }
};

}  // namespace

void run_avx2(const GridView& grid, const Batch& batch) { run_batch<Avx2Group>(grid, batch); }

}  // namespace vtloc::geometry::grid_kernel
#endif
