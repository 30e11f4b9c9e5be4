#pragma once
// The O(m) part of the push-through UKF update (ukf_update.cpp) on plain data: from the 3m × 13
// sigma-point predictions Y, the measurement y, the noise variances V and the mean weights w,
//   ŷ = Y w,   S = V^(−1/2) (Y − ŷ 1ᵀ),   s = V^(−1/2) (y − ŷ),
//   G = Sᵀ S  (13 × 13)   and   b = Sᵀ s  (13),
// in one pass over blocks of rows that stay in L1. One source, three instruction sets: the
// algorithm is written on "quads" of four doubles (four consecutive rows); a quad is four
// scalars (portable), two SSE2 registers or one 256-bit AVX2 register. All perform the same
// IEEE operations in the same order, so they give the same bits (tested). Every product sum runs
// over rows in increasing order within each of the four row classes r mod 4, then adds the classes
// as (c0 + c1) + (c2 + c3).
//
// Included by the two units only; everything here has internal linkage (see the grid kernel).
#include <cstddef>

namespace vtloc::mupf::ukf_kernel {

constexpr int kSigma = 13;

struct MomentsInput {
  const double* y;  // column-major 3m × 13, leading dimension ld
  std::size_t ld;
  std::size_t rows;
  const double* measurement;   // 3m
  const double* variances;     // 3m, > 0
  const double* mean_weights;  // 13
};

struct Moments {
  double g[kSigma][kSigma];  // symmetric
  double b[kSigma];
};

/// Plain C++: runs everywhere, and is the reference of the others.
void moments_portable(const MomentsInput& in, Moments& out);
/// Only when geometry::simd_level_available(SimdLevel::sse2).
void moments_sse2(const MomentsInput& in, Moments& out);
/// Only when geometry::simd_level_available(SimdLevel::avx2).
void moments_avx2(const MomentsInput& in, Moments& out);

namespace {

constexpr std::size_t kQuads = 16;  // rows per block = 4 · kQuads
constexpr int kCols = kSigma + 1;   // S and s side by side
// Column blocks of the Gram tiles: 3 × 3 tiles keep 9 accumulators and 6 operands in registers.
constexpr int kBlockStart[] = {0, 3, 6, 9, 12, 14};
constexpr int kBlocks = 5;

/// Q supplies: Q::load(const double*) (4 aligned doubles), Q::loadu, Q::store (aligned),
/// Q::set1(double), Q::zero(), and add, sub, mul, div, sqrt as free functions on Q (found by
/// argument-dependent lookup or overloads in the including unit).
template <class Q>
struct MomentsKernel {
  // Accumulates the tile rows [i0, i0+BI) × columns [k0, k0+BK) over the block's quads.
  template <int BI, int BK>
  static void tile(const Q (&block)[kCols][kQuads], std::size_t quads, int i0, int k0,
                   Q (&acc)[kCols][kCols]) {
    Q a[BI][BK];
    for (int i = 0; i < BI; ++i)
      for (int k = 0; k < BK; ++k) a[i][k] = acc[i0 + i][k0 + k];
    for (std::size_t q = 0; q < quads; ++q) {
      Q col[BK];
      for (int k = 0; k < BK; ++k) col[k] = block[k0 + k][q];
      for (int i = 0; i < BI; ++i) {
        const Q row = block[i0 + i][q];
        for (int k = 0; k < BK; ++k) a[i][k] = add(a[i][k], mul(row, col[k]));
      }
    }
    for (int i = 0; i < BI; ++i)
      for (int k = 0; k < BK; ++k) acc[i0 + i][k0 + k] = a[i][k];
  }

  template <int BI>
  static void tile_row(const Q (&block)[kCols][kQuads], std::size_t quads, int i0, int k0, int bk,
                       Q (&acc)[kCols][kCols]) {
    if (bk == 3) {
      tile<BI, 3>(block, quads, i0, k0, acc);
    } else {
      tile<BI, 2>(block, quads, i0, k0, acc);
    }
  }

  static void run(const MomentsInput& in, Moments& out) {
    alignas(32) Q acc[kCols][kCols];
    for (int i = 0; i < kCols; ++i)
      for (int k = 0; k < kCols; ++k) acc[i][k] = Q::zero();
    alignas(32) Q block[kCols][kQuads];
    Q w[kSigma];
    for (int j = 0; j < kSigma; ++j) w[j] = Q::set1(in.mean_weights[j]);
    const Q one = Q::set1(1.0);
    for (std::size_t r0 = 0; r0 < in.rows; r0 += 4 * kQuads) {
      const std::size_t nr = in.rows - r0 < 4 * kQuads ? in.rows - r0 : 4 * kQuads;
      const std::size_t quads = (nr + 3) / 4;
      for (std::size_t q = 0; q < quads; ++q) {
        const std::size_t r = r0 + 4 * q;
        Q yj[kSigma], meas, var;
        if (r + 4 <= in.rows) {
          for (int j = 0; j < kSigma; ++j) yj[j] = Q::loadu(in.y + j * in.ld + r);
          meas = Q::loadu(in.measurement + r);
          var = Q::loadu(in.variances + r);
        } else {  // the last rows, padded with zeros (their S and s rows are then exactly 0)
          alignas(32) double t[kSigma + 2][4] = {};
          for (std::size_t l = 0; r + l < in.rows; ++l) {
            for (int j = 0; j < kSigma; ++j) t[j][l] = in.y[j * in.ld + r + l];
            t[kSigma][l] = in.measurement[r + l];
            t[kSigma + 1][l] = in.variances[r + l];
          }
          for (std::size_t l = in.rows - r; l < 4; ++l) t[kSigma + 1][l] = 1.0;
          for (int j = 0; j < kSigma; ++j) yj[j] = Q::load(t[j]);
          meas = Q::load(t[kSigma]);
          var = Q::load(t[kSigma + 1]);
        }
        Q mean = mul(w[0], yj[0]);
        for (int j = 1; j < kSigma; ++j) mean = add(mean, mul(w[j], yj[j]));
        const Q inv_sd = div(one, sqrt(var));
        for (int j = 0; j < kSigma; ++j) block[j][q] = mul(inv_sd, sub(yj[j], mean));
        block[kSigma][q] = mul(inv_sd, sub(meas, mean));
      }
      // Lower block triangle of [S s]ᵀ [S s] (diagonal tiles computed whole).
      for (int bi = 0; bi < kBlocks; ++bi) {
        const int i0 = kBlockStart[bi], ni = kBlockStart[bi + 1] - i0;
        for (int bk = 0; bk <= bi; ++bk) {
          const int k0 = kBlockStart[bk], nk = kBlockStart[bk + 1] - k0;
          if (ni == 3) {
            tile_row<3>(block, quads, i0, k0, nk, acc);
          } else {
            tile_row<2>(block, quads, i0, k0, nk, acc);
          }
        }
      }
    }
    for (int i = 0; i < kCols; ++i) {
      for (int k = 0; k <= i; ++k) {
        alignas(32) double lanes[4];
        acc[i][k].store(lanes);
        const double v = (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]);
        if (i < kSigma) {
          out.g[i][k] = v;
          out.g[k][i] = v;
        } else if (k < kSigma) {
          out.b[k] = v;
        }
      }
    }
  }
};

}  // namespace
}  // namespace vtloc::mupf::ukf_kernel
