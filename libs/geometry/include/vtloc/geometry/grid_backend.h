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
// Narrow band (GridOptions::band > 0): only the nodes within `band` of the surface are exact
// (scanned from the triangles); the others are the trilinear blend of exact values on a lattice
// coarse_factor times coarser, whose own error is bounded the same way, so that
//     | d~ - d(q) |  <=  (sqrt(3)/2) * h  +  float_slack   when d(q) < band - sqrt(3) h
// (all eight corners of q's cell are then exact), and <= (sqrt(3)/2) (1 + coarse_factor) h +
// float_slack elsewhere (far_distance_error_bound()). The build is then a small fraction of the
// exact one (most nodes need no query).
//
// Queries outside the grid (or non-finite) go to the exact backend and match it exactly, unless
// the far field is `clamped`: then a finite query q outside the grid is answered from the grid at
// its clamp q' onto the grid box: point = c~(q'), squared_distance = |q - c~(q')|^2. That point
// lies on (or within the grid's bound of) the surface, so the distance is an upper bound of the
// true one up to that bound, and its relative error shrinks as q moves away (the far field of a
// global localisation's prior, where particles only need a direction towards the object).
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "vtloc/geometry/exact_backend.h"

namespace vtloc::geometry {

namespace grid_kernel {
struct PoseMap;
}

/// How queries outside the grid are answered (see the top of the file).
enum class FarField { exact, clamped };

struct GridOptions {
  double cell_size = 0.0;       // metres; when > 0 it overrides `resolution`
  int resolution = 96;          // nodes along the largest side of the (bounds + margin) box
  double margin = 0.05;         // metres added on every side of the mesh bounding box
  bool signed_distance = true;  // sign by pseudo-normals when the mesh is closed
  FarField far_field = FarField::exact;
  double band = 0.0;      // metres; > 0: the narrow band build (see the top); 0: every node exact
  int coarse_factor = 3;  // the narrow band build's coarse lattice, in cells
};

class GridBackend final : public NearestPointBackend {
 public:
  /// Builds the grid in parallel (TBB); the result does not depend on the thread count.
  GridBackend(std::shared_ptr<const ExactBackend> exact, const GridOptions& options = {});
  explicit GridBackend(const TriangleMesh& mesh, const GridOptions& options = {});
  /// A grid whose node values were built before (node_values() of a grid with the same exact
  /// backend and options), written in place by `fill`, given the 4 × node count floats (it
  /// throws to abandon the grid): the grid cache reads them straight from its file. No build.
  GridBackend(std::shared_ptr<const ExactBackend> exact, const GridOptions& options,
              const std::function<void(std::span<float>)>& fill);
  /// The nodes' (ox, oy, oz, s), x fastest: 4 × node_counts().prod() floats.
  std::span<const float> node_values() const;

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
  /// The guaranteed bound on |distance(grid) - distance(exact)| inside the grid (see above;
  /// with a narrow band, for queries closer than band() - sqrt(3) h to the surface).
  double distance_error_bound() const;
  /// The bound everywhere in the grid (distance_error_bound() without a narrow band).
  double far_distance_error_bound() const;
  /// The narrow band's width (0: every node exact).
  double band() const { return band_; }
  FarField far_field() const { return far_field_; }
  const ExactBackend& exact() const { return *exact_; }

 private:
  struct alignas(16) Node {
    float ox, oy, oz, s;
  };
  // The lattice, sign and far field from the options (nodes allocated, not filled).
  void init_lattice(const GridOptions& options);
  // Returns false when q is outside the grid; otherwise fills the interpolated values.
  bool interpolate(const Vector3& q, float out[4]) const;
  // The blend at grid coordinates g (inside the grid, checked by the caller).
  void blend(double gx, double gy, double gz, float out[4]) const;
  // The blend in cell `index` (of its lowest node) at fractions t.
  void blend_cell(std::size_t index, float tx, float ty, float tz, float out[4]) const;
  ClosestPoint lookup(const Vector3& q) const;
  // The clamped far field's answer for a finite query outside the grid.
  ClosestPoint clamped_lookup(const Vector3& q) const;
  // The answer outside the grid (or for a non-finite query): clamped or exact, by far_field_.
  ClosestPoint outside_closest(const Vector3& q) const;
  // The fused kernel's answer outside the grid (context: this), by outside_closest.
  static void answer_outside(const void* context, const grid_kernel::PoseMap& pose,
                             const double p[3], double h[3], double* squared);

  std::shared_ptr<const ExactBackend> exact_;
  Vector3 origin_ = Vector3::Zero();
  double h_ = 0.0, inv_h_ = 0.0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  bool signed_ = false;
  FarField far_field_ = FarField::exact;
  double band_ = 0.0;
  int coarse_factor_ = 1;
  std::vector<Node> nodes_;
};

std::unique_ptr<NearestPointBackend> make_grid_backend(const TriangleMesh& mesh,
                                                       const GridOptions& options = {});

}  // namespace vtloc::geometry
