// Area-weighted and visibility-filtered surface sampling.
#include "vtloc/geometry/sampling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vtloc/geometry/mesh_ops.h"

namespace vtloc::geometry {
namespace {

// Cumulative areas over a subset of faces; sample picks a face then a uniform point in it.
class AreaSampler {
 public:
  AreaSampler(const TriangleMesh& mesh, std::vector<std::size_t> faces)
      : mesh_(mesh), faces_(std::move(faces)) {
    double total = 0.0;
    for (std::size_t f : faces_) {
      total += face_area(mesh_, f);
      cumulative_.push_back(total);
    }
  }
  bool empty() const { return faces_.empty() || !(cumulative_.back() > 0.0); }

  SurfaceSample draw(std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double r = u(rng) * cumulative_.back();
    const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), r);
    const std::size_t k = std::min<std::size_t>(it - cumulative_.begin(), faces_.size() - 1);
    const std::size_t f = faces_[k];
    const auto& t = mesh_.faces[f];
    // Uniform in the triangle: sqrt warps the first coordinate to compensate area growth.
    const double s = std::sqrt(u(rng));
    const double v = u(rng);
    SurfaceSample out;
    out.point = (1.0 - s) * mesh_.vertices[t[0]] + s * (1.0 - v) * mesh_.vertices[t[1]] +
                s * v * mesh_.vertices[t[2]];
    out.normal = face_normal(mesh_, f);
    out.face = f;
    return out;
  }

 private:
  const TriangleMesh& mesh_;
  std::vector<std::size_t> faces_;
  std::vector<double> cumulative_;
};

}  // namespace

std::vector<SurfaceSample> sample_surface(const TriangleMesh& mesh, std::size_t n,
                                          std::mt19937_64& rng) {
  std::vector<std::size_t> all(mesh.faces.size());
  for (std::size_t f = 0; f < all.size(); ++f) all[f] = f;
  const AreaSampler sampler(mesh, std::move(all));
  if (sampler.empty()) throw std::invalid_argument("cannot sample a mesh with zero area");
  std::vector<SurfaceSample> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(sampler.draw(rng));
  return out;
}

std::vector<SurfaceSample> sample_surface(const TriangleMesh& mesh, std::size_t n,
                                          std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return sample_surface(mesh, n, rng);
}

bool is_visible(const RayCaster& caster, const Vector3& viewpoint, const Vector3& point,
                double relative_tolerance) {
  const Vector3 d = point - viewpoint;
  const double dist = d.norm();
  if (!(dist > 0.0)) return false;
  const auto hit = caster.first_hit(viewpoint, d);
  return !hit || hit->distance >= dist * (1.0 - relative_tolerance) - 1e-9;
}

std::vector<SurfaceSample> sample_visible(const RayCaster& caster, const Vector3& viewpoint,
                                          std::size_t n, std::mt19937_64& rng,
                                          const VisibleSamplingOptions& options) {
  const TriangleMesh& mesh = caster.mesh();
  // A planar face is front-facing everywhere or nowhere: n . (v - p) is constant on its plane.
  std::vector<std::size_t> front;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    if (face_normal(mesh, f).dot(viewpoint - mesh.vertices[mesh.faces[f][0]]) > 0.0) {
      front.push_back(f);
    }
  }
  std::vector<SurfaceSample> out;
  const AreaSampler sampler(mesh, std::move(front));
  if (sampler.empty() || n == 0) return out;
  out.reserve(n);
  const std::size_t budget = n * std::max<std::size_t>(options.max_candidates_per_sample, 1);
  for (std::size_t tries = 0; tries < budget && out.size() < n; ++tries) {
    SurfaceSample s = sampler.draw(rng);
    if (is_visible(caster, viewpoint, s.point, options.relative_tolerance)) {
      out.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace vtloc::geometry
