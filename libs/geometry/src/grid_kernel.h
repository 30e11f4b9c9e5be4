#pragma once
// The grid backend's fused pose kernel (GridBackend::closest_from_poses) on plain data, so that
// one instruction-set variant can live in its own translation unit compiled with wider SIMD
// (grid_kernel_avx2.cpp, -mavx2) without sharing any inline library code with the rest of the
// program. Every variant performs the same IEEE operations in the same order (no FMA
// contraction: no variant is compiled with FMA enabled), so all give the same bits; tests
// check that.
//
// This header is included by the variants only. Everything in it has internal linkage: a
// function compiled with -mavx2 must never be merged by the linker with one compiled without.
#include <cstddef>
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace vtloc::geometry::grid_kernel {

/// A pose as the kernel uses it: q = Rᵀ(p − t) in grid coordinates is g = A p + b.
struct PoseMap {
  double r[3][3];  // R
  double a[3][3];  // Rᵀ / h
  double t[3];
  double b[3];  // −(Rᵀ t + origin) / h
};

struct GridView {
  const float* nodes;  // (ox, oy, oz, s) per node, x fastest, 16-byte aligned
  std::size_t nx, ny;
  double gmax[3];  // largest grid coordinate per axis (node count − 1)
  int lim[3];      // largest lower-cell index per axis (node count − 2)
};

/// Answers one (point, pose) the grid cannot (outside it or not finite): the root-frame
/// closest point h and its squared distance.
using OutsideQuery = void (*)(const void* context, const PoseMap& pose, const double p[3],
                              double h[3], double* squared);

struct Batch {
  const PoseMap* poses;
  std::size_t pose_count;
  const double* points;  // x y z per point
  std::size_t point_count;
  double* points_out;  // may be null; column j at points_out + j·ld
  std::size_t ld;
  double* squared_out;  // may be null; column j at squared_out + j·squared_ld
  std::size_t squared_ld;
  OutsideQuery outside;
  const void* context;
};

/// Plain C++, one lane at a time: runs everywhere, and is the reference of the others.
void run_portable(const GridView& grid, const Batch& batch);
/// Only when simd_level_available(SimdLevel::sse2).
void run_sse2(const GridView& grid, const Batch& batch);
/// Only when simd_level_available(SimdLevel::avx2).
void run_avx2(const GridView& grid, const Batch& batch);

namespace {

constexpr std::size_t kLanes = 4;   // points per group
constexpr std::size_t kBlock = 32;  // points per block, run through all poses

inline std::size_t least(std::size_t a, std::size_t b) { return a < b ? a : b; }

#if defined(__SSE2__)
/// From the blended (ox, oy, oz, s) of four points (one register each): the offsets
/// u = (|s| / |o|) o to the closest points (u = o where |o| vanishes) and the distances |s|
/// (|o| there), one register per coordinate, in single precision.
struct Normalised {
  __m128 u[3];
  __m128 dist;
};
inline Normalised normalise(__m128 ox, __m128 oy, __m128 oz, __m128 s) {
  _MM_TRANSPOSE4_PS(ox, oy, oz, s);
  const __m128 len2 =
      _mm_add_ps(_mm_add_ps(_mm_mul_ps(ox, ox), _mm_mul_ps(oy, oy)), _mm_mul_ps(oz, oz));
  const __m128 len = _mm_sqrt_ps(len2);
  const __m128 d = _mm_andnot_ps(_mm_set1_ps(-0.0f), s);
  const __m128 regular = _mm_cmpgt_ps(len, _mm_set1_ps(1e-15f));
  const __m128 ratio = _mm_div_ps(d, len);  // inf/NaN where not regular: not selected
  const __m128 scale =
      _mm_or_ps(_mm_and_ps(regular, ratio), _mm_andnot_ps(regular, _mm_set1_ps(1.0f)));
  Normalised n;
  n.dist = _mm_or_ps(_mm_and_ps(regular, d), _mm_andnot_ps(regular, len));
  n.u[0] = _mm_mul_ps(scale, ox);
  n.u[1] = _mm_mul_ps(scale, oy);
  n.u[2] = _mm_mul_ps(scale, oz);
  return n;
}
#endif

/// The loop shared by the variants. `Group::run` maps four points (x, y, z arrays) through one
/// pose to their root-frame closest points hx, hy, hz and squared distances sq, and returns a
/// mask whose bit l is set when point l was answered from the grid. Points go in blocks, each
/// block through all poses, so the sigma points of one point hit neighbouring cells in cache.
template <class Group>
inline void run_batch(const GridView& grid, const Batch& batch) {
  const std::size_t m = batch.point_count, k = batch.pose_count;
  alignas(32) double px[kBlock], py[kBlock], pz[kBlock];
  alignas(32) double hx[kLanes], hy[kLanes], hz[kLanes], sq[kLanes];
  for (std::size_t first = 0; first < m; first += kBlock) {
    const std::size_t count = least(kBlock, m - first);
    const std::size_t padded = (count + kLanes - 1) / kLanes * kLanes;
    for (std::size_t i = 0; i < padded; ++i) {
      const double* p = batch.points + 3 * (first + least(i, count - 1));  // pad with the last
      px[i] = p[0];
      py[i] = p[1];
      pz[i] = p[2];
    }
    for (std::size_t j = 0; j < k; ++j) {
      const PoseMap& pm = batch.poses[j];
      double* hout = batch.points_out ? batch.points_out + j * batch.ld + 3 * first : nullptr;
      double* sqout =
          batch.squared_out ? batch.squared_out + j * batch.squared_ld + first : nullptr;
      for (std::size_t g0 = 0; g0 < padded; g0 += kLanes) {
        const unsigned inside = Group::run(pm, grid, px + g0, py + g0, pz + g0, hx, hy, hz, sq);
        const std::size_t lanes = least(kLanes, count - g0);
        if (inside == 0xFu && lanes == kLanes) {  // the common case: whole group, all inside
          if (hout) Group::store_interleaved(hx, hy, hz, hout + 3 * g0);
          if (sqout)
            for (std::size_t l = 0; l < kLanes; ++l) sqout[g0 + l] = sq[l];
          continue;
        }
        for (std::size_t l = 0; l < lanes; ++l) {
          const std::size_t i = g0 + l;
          if (!(inside >> l & 1u)) {
            const double p[3] = {px[i], py[i], pz[i]};
            double h[3];
            batch.outside(batch.context, pm, p, h, &sq[l]);
            hx[l] = h[0];
            hy[l] = h[1];
            hz[l] = h[2];
          }
          if (hout) {
            hout[3 * i] = hx[l];
            hout[3 * i + 1] = hy[l];
            hout[3 * i + 2] = hz[l];
          }
          if (sqout) sqout[i] = sq[l];
        }
      }
    }
  }
}

}  // namespace
}  // namespace vtloc::geometry::grid_kernel
