#pragma once
// Fast nearest-point queries from a precomputed regular grid, exact fallback outside it.
//
// Each grid node x_i stores, in single precision, the offset o_i = c(x_i) - x_i to its exact
// closest surface point and the exact signed distance s_i (negative inside; unsigned when the
// mesh is not closed or signing is off). A query q inside the grid interpolates both
// trilinearly, s~ = sum w_i s_i and o~ = sum w_i o_i, and returns
//     distance d~ = |s~|,   point = q + d~ * o~ / |o~|,   squared_distance = d~^2
// (so squared_distance == |query - point|^2 as the interface requires).
//
// Guaranteed bound (stated and tested): for every query inside the grid,
//     | d~ - d(q) |  <=  (sqrt(3)/2) * h  +  float_slack,
// with h the cell size and float_slack = 1e-6 * (largest grid side). Proof: s is 1-Lipschitz
// (so is |s|), the weights w_i >= 0 sum to 1, hence |s~ - s(q)| <= sum w_i |x_i - q|
// <= sqrt(sum w_i |x_i - q|^2) = h * sqrt(sum_k t_k (1 - t_k)) <= (sqrt(3)/2) h, with t_k the
// fractional cell coordinates; and ||s~| - |s(q)|| <= |s~ - s(q)|. The slack covers float storage.
// Where all 8 corners project onto one planar face (from the same side), o and s are affine in q
// and the interpolation is exact up to float rounding; errors concentrate near edges, vertices
// and the medial axis. The returned point's direction comes from o~ and is not bounded there.
// Queries outside the grid (or non-finite) go to the exact backend and match it exactly.
#include <memory>
#include <vector>

#include "vtloc/geometry/exact_backend.h"

namespace vtloc::geometry {

struct GridOptions {
  double cell_size = 0.0;       // metres; when > 0 it overrides `resolution`
  int resolution = 96;          // nodes along the largest side of the (bounds + margin) box
  double margin = 0.05;         // metres added on every side of the mesh bounding box
  bool signed_distance = true;  // sign by pseudo-normals when the mesh is closed
};

class GridBackend final : public NearestPointBackend {
 public:
  /// Builds the grid in parallel (TBB); the result does not depend on the thread count.
  GridBackend(std::shared_ptr<const ExactBackend> exact, const GridOptions& options = {});
  explicit GridBackend(const TriangleMesh& mesh, const GridOptions& options = {});

  ClosestPoint closest(const Vector3& query) const override;
  double squared_distance(const Vector3& query) const override;
  void closest_batch(std::span<const Vector3> queries, std::span<ClosestPoint> out) const override;
  std::string name() const override { return "grid"; }

  /// Closest points of root-frame points seen from several object poses, in the root frame: for
  /// point i and pose j = (R, t), the query is q = Rᵀ(pᵢ − t) and, when `points_out` is not null,
  ///   points_out[j·ld + 3i + c] = (R · closest(q) + t)_c   (c = 0, 1, 2),
  /// and when `squared_out` is not null, squared_out[j·squared_ld + i] = |closest(q) − q|².
  /// The filter's hot loop: points go in blocks, each block through all poses, four points at a
  /// time, with the grid coordinates of q formed in double straight from pᵢ and the blend,
  /// normalisation and offset in single precision; so it agrees with closest() up to float
  /// rounding (≈ 1e-7 relative to the offset) inside the grid, and exactly (the exact backend)
  /// outside it. Every value depends only on its (point, pose), not on the batch. Its
  /// instruction set is simd_level() (vtloc/geometry/simd.h); every level gives the same bits.
  void closest_from_poses(std::span<const Pose> poses, std::span<const Vector3> points,
                          double* points_out, std::size_t ld, double* squared_out,
                          std::size_t squared_ld) const;

  /// Interpolated signed distance (exact backend's outside the grid). Needs is_signed().
  double signed_distance(const Vector3& query) const;
  bool is_signed() const { return signed_; }
  /// Unit gradient of the (signed, or unsigned when !is_signed()) distance: -sign(s~) o~/|o~|
  /// from the interpolated values, so it is exact wherever the interpolation is; from the exact
  /// backend outside the grid; zero where undefined (on the surface).
  Vector3 distance_gradient(const Vector3& query) const;
  /// True when the query is answered from the grid (not by the exact fallback).
  bool in_grid(const Vector3& query) const;
  double cell_size() const { return h_; }
  Eigen::Vector3i node_counts() const { return {nx_, ny_, nz_}; }
  Eigen::AlignedBox3d bounds() const;
  /// The guaranteed bound on |distance(grid) - distance(exact)| inside the grid (see above).
  double distance_error_bound() const;
  const ExactBackend& exact() const { return *exact_; }

 private:
  struct alignas(16) Node {
    float ox, oy, oz, s;
  };
  // Returns false when q is outside the grid; otherwise fills the interpolated values.
  bool interpolate(const Vector3& q, float out[4]) const;
  // The blend at grid coordinates g (inside the grid, checked by the caller).
  void blend(double gx, double gy, double gz, float out[4]) const;
  // The blend in cell `index` (of its lowest node) at fractions t.
  void blend_cell(std::size_t index, float tx, float ty, float tz, float out[4]) const;
  ClosestPoint lookup(const Vector3& q) const;

  std::shared_ptr<const ExactBackend> exact_;
  Vector3 origin_ = Vector3::Zero();
  double h_ = 0.0, inv_h_ = 0.0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  bool signed_ = false;
  std::vector<Node> nodes_;
};

std::unique_ptr<NearestPointBackend> make_grid_backend(const TriangleMesh& mesh,
                                                       const GridOptions& options = {});

}  // namespace vtloc::geometry
