#pragma once
// Surface sampling: uniform by area, and the part visible from a viewpoint (with occlusion).
// Every draw comes from the generator passed in, so results are reproducible from its seed.
#include <cstdint>
#include <random>
#include <vector>

#include "vtloc/geometry/ray_caster.h"

namespace vtloc::geometry {

struct SurfaceSample {
  Vector3 point = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();  // outward unit face normal
  std::size_t face = 0;
};

/// n points uniformly distributed over the surface (face chosen with probability proportional
/// to its area, then a uniform point inside it).
std::vector<SurfaceSample> sample_surface(const TriangleMesh& mesh, std::size_t n,
                                          std::mt19937_64& rng);
std::vector<SurfaceSample> sample_surface(const TriangleMesh& mesh, std::size_t n,
                                          std::uint64_t seed);

struct VisibleSamplingOptions {
  /// Stop after this many candidates per requested sample (guards against viewpoints that see
  /// almost nothing); the result then has fewer than n samples.
  std::size_t max_candidates_per_sample = 200;
  /// A candidate is visible when the ray from the viewpoint first hits the mesh no closer than
  /// |candidate - viewpoint| * (1 - relative_tolerance) - 1e-9.
  double relative_tolerance = 1e-7;
};

/// Up to n points uniformly distributed over the surface area visible from `viewpoint` (mesh
/// frame): only faces facing the viewpoint are sampled (back faces excluded) and a candidate is
/// kept when the first hit of the ray from the viewpoint towards it is the candidate itself.
std::vector<SurfaceSample> sample_visible(const RayCaster& caster, const Vector3& viewpoint,
                                          std::size_t n, std::mt19937_64& rng,
                                          const VisibleSamplingOptions& options = {});

/// True when `point` (on the surface) is seen from `viewpoint` (same rule as sample_visible).
bool is_visible(const RayCaster& caster, const Vector3& viewpoint, const Vector3& point,
                double relative_tolerance = 1e-7);

}  // namespace vtloc::geometry
