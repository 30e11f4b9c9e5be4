// The baseline variants of the grid pose kernel: plain C++ one lane at a time (every CPU; the
// reference) and SSE2 packets (x86-64, whose baseline includes SSE2), with the same IEEE
// operations in the same order.
#include <cmath>

#include "grid_kernel.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif

namespace vtloc::geometry::grid_kernel {
namespace {

#if defined(__SSE2__)

inline __m128 lerp(__m128 a, __m128 b, __m128 t) {
  return _mm_add_ps(a, _mm_mul_ps(t, _mm_sub_ps(b, a)));
}

struct Sse2Group {
  static unsigned run(const PoseMap& pm, const GridView& grid, const double* x, const double* y,
                      const double* z, double* hx, double* hy, double* hz, double* sq) {
    // Grid coordinates g = A p + b, inside test (NaN counts as outside), cells and fractions.
    unsigned inside = 0;
    __m128d g[3][2];
    for (std::size_t h = 0; h < 2; ++h) {
      const __m128d px = _mm_load_pd(x + 2 * h), py = _mm_load_pd(y + 2 * h),
                    pz = _mm_load_pd(z + 2 * h);
      __m128d ok = _mm_castsi128_pd(_mm_set1_epi32(-1));
      for (int c = 0; c < 3; ++c) {
        g[c][h] = _mm_add_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_set1_pd(pm.a[c][0]), px),
                                                   _mm_mul_pd(_mm_set1_pd(pm.a[c][1]), py)),
                                        _mm_mul_pd(_mm_set1_pd(pm.a[c][2]), pz)),
                             _mm_set1_pd(pm.b[c]));
        ok = _mm_and_pd(ok, _mm_and_pd(_mm_cmpge_pd(g[c][h], _mm_setzero_pd()),
                                       _mm_cmple_pd(g[c][h], _mm_set1_pd(grid.gmax[c]))));
      }
      inside |= static_cast<unsigned>(_mm_movemask_pd(ok)) << (2 * h);
    }
    alignas(16) int cell[3][kLanes];
    alignas(16) float t[3][kLanes];
    for (int c = 0; c < 3; ++c) {
      __m128i i = _mm_unpacklo_epi64(_mm_cvttpd_epi32(g[c][0]), _mm_cvttpd_epi32(g[c][1]));
      const __m128i l = _mm_set1_epi32(grid.lim[c]);
      const __m128i over = _mm_cmpgt_epi32(i, l);
      i = _mm_or_si128(_mm_and_si128(over, l), _mm_andnot_si128(over, i));
      _mm_store_si128(reinterpret_cast<__m128i*>(cell[c]), i);
      const __m128 t0 = _mm_cvtpd_ps(_mm_sub_pd(g[c][0], _mm_cvtepi32_pd(i)));
      const __m128 t1 =
          _mm_cvtpd_ps(_mm_sub_pd(g[c][1], _mm_cvtepi32_pd(_mm_shuffle_epi32(i, 0x0E))));
      _mm_store_ps(t[c], _mm_movelh_ps(t0, t1));
    }
    // Trilinear blend of the four channels (ox, oy, oz, s) of each inside point: along x, then
    // y, then z.
    const std::size_t sy = grid.nx, sz = grid.nx * grid.ny;
    __m128 v[kLanes];
    for (std::size_t l = 0; l < kLanes; ++l) {
      if (!(inside >> l & 1u)) {
        v[l] = _mm_setzero_ps();
        continue;
      }
      const float* n = grid.nodes + 4 * ((static_cast<std::size_t>(cell[2][l]) * grid.ny +
                                          static_cast<std::size_t>(cell[1][l])) *
                                             grid.nx +
                                         static_cast<std::size_t>(cell[0][l]));
      const __m128 tx = _mm_set1_ps(t[0][l]), ty = _mm_set1_ps(t[1][l]), tz = _mm_set1_ps(t[2][l]);
      const auto at = [n](std::size_t offset) { return _mm_load_ps(n + 4 * offset); };
      const __m128 x00 = lerp(at(0), at(1), tx);
      const __m128 x10 = lerp(at(sy), at(sy + 1), tx);
      const __m128 x01 = lerp(at(sz), at(sz + 1), tx);
      const __m128 x11 = lerp(at(sz + sy), at(sz + sy + 1), tx);
      v[l] = lerp(lerp(x00, x10, ty), lerp(x01, x11, ty), tz);
    }
    // h = p + R u and the squared distance, in double precision.
    const Normalised nu = normalise(v[0], v[1], v[2], v[3]);
    const double* p[3] = {x, y, z};
    double* out[3] = {hx, hy, hz};
    for (std::size_t h = 0; h < kLanes; h += 2) {
      const auto half = [h](__m128 f) { return _mm_cvtps_pd(h == 0 ? f : _mm_movehl_ps(f, f)); };
      const __m128d dd = half(nu.dist);
      _mm_store_pd(sq + h, _mm_mul_pd(dd, dd));
      const __m128d ux = half(nu.u[0]), uy = half(nu.u[1]), uz = half(nu.u[2]);
      for (int c = 0; c < 3; ++c) {
        const __m128d ru = _mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_set1_pd(pm.r[c][0]), ux),
                                                 _mm_mul_pd(_mm_set1_pd(pm.r[c][1]), uy)),
                                      _mm_mul_pd(_mm_set1_pd(pm.r[c][2]), uz));
        _mm_store_pd(out[c] + h, _mm_add_pd(_mm_load_pd(p[c] + h), ru));
      }
    }
    return inside;
  }

  // x0 y0 z0 x1 y1 z1 x2 y2 z2 x3 y3 z3
  static void store_interleaved(const double* hx, const double* hy, const double* hz, double* o) {
    for (std::size_t h = 0; h < kLanes; h += 2, o += 6) {
      const __m128d x = _mm_load_pd(hx + h), y = _mm_load_pd(hy + h), z = _mm_load_pd(hz + h);
      _mm_storeu_pd(o, _mm_unpacklo_pd(x, y));
      _mm_storeu_pd(o + 2, _mm_shuffle_pd(z, x, 2));  // z_h, x_h+1
      _mm_storeu_pd(o + 4, _mm_unpackhi_pd(y, z));
    }
  }
};

#endif  // __SSE2__

inline float lerp(float a, float b, float t) { return a + t * (b - a); }

struct PortableGroup {
  static unsigned run(const PoseMap& pm, const GridView& grid, const double* x, const double* y,
                      const double* z, double* hx, double* hy, double* hz, double* sq) {
    unsigned inside = 0;
    const std::size_t sy = grid.nx, sz = grid.nx * grid.ny;
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double p[3] = {x[l], y[l], z[l]};
      bool ok = true;
      int cell[3] = {0, 0, 0};
      float t[3] = {0.0f, 0.0f, 0.0f};
      for (int c = 0; c < 3; ++c) {
        const double g = ((pm.a[c][0] * p[0] + pm.a[c][1] * p[1]) + pm.a[c][2] * p[2]) + pm.b[c];
        ok = ok && g >= 0.0 && g <= grid.gmax[c];
        if (ok) {
          const int i = static_cast<int>(g);
          cell[c] = i > grid.lim[c] ? grid.lim[c] : i;
          t[c] = static_cast<float>(g - cell[c]);
        }
      }
      float v[4] = {0.0f, 0.0f, 0.0f, 0.0f};
      if (ok) {
        inside |= 1u << l;
        const float* n =
            grid.nodes +
            4 * ((static_cast<std::size_t>(cell[2]) * grid.ny + static_cast<std::size_t>(cell[1])) *
                     grid.nx +
                 static_cast<std::size_t>(cell[0]));
        for (int ch = 0; ch < 4; ++ch) {
          const auto at = [n, ch](std::size_t offset) { return n[4 * offset + ch]; };
          const float x00 = lerp(at(0), at(1), t[0]);
          const float x10 = lerp(at(sy), at(sy + 1), t[0]);
          const float x01 = lerp(at(sz), at(sz + 1), t[0]);
          const float x11 = lerp(at(sz + sy), at(sz + sy + 1), t[0]);
          v[ch] = lerp(lerp(x00, x10, t[1]), lerp(x01, x11, t[1]), t[2]);
        }
      }
      const float len = std::sqrt((v[0] * v[0] + v[1] * v[1]) + v[2] * v[2]);
      const float d = std::abs(v[3]);
      const bool regular = len > 1e-15f;
      const float scale = regular ? d / len : 1.0f;
      const double dd = regular ? d : len;
      sq[l] = dd * dd;
      const double u[3] = {scale * v[0], scale * v[1], scale * v[2]};
      double* out[3] = {hx, hy, hz};
      for (int c = 0; c < 3; ++c)
        out[c][l] = p[c] + ((pm.r[c][0] * u[0] + pm.r[c][1] * u[1]) + pm.r[c][2] * u[2]);
    }
    return inside;
  }

  static void store_interleaved(const double* hx, const double* hy, const double* hz, double* o) {
    for (std::size_t l = 0; l < kLanes; ++l) {
      o[3 * l] = hx[l];
      o[3 * l + 1] = hy[l];
      o[3 * l + 2] = hz[l];
    }
  }
};

}  // namespace

void run_portable(const GridView& grid, const Batch& batch) {
  run_batch<PortableGroup>(grid, batch);
}

#if defined(__SSE2__)
void run_sse2(const GridView& grid, const Batch& batch) { run_batch<Sse2Group>(grid, batch); }
#else  // never called then (simd_level_available), but must link
void run_sse2(const GridView& grid, const Batch& batch) { run_portable(grid, batch); }
#endif

#if !defined(VTLOC_SIMD_AVX2)  // never called then (simd_level_available), but must link
void run_avx2(const GridView& grid, const Batch& batch) { run_sse2(grid, batch); }
#endif

}  // namespace vtloc::geometry::grid_kernel
