#pragma once
// First intersection of rays with a mesh (CGAL AABB tree in the .cpp). Thread-safe once built.
#include <memory>
#include <optional>

#include "vtloc/geometry/exact_backend.h"

namespace vtloc::geometry {

struct RayHit {
  double distance = 0.0;  // along the normalised direction, from the origin
  Vector3 point = Vector3::Zero();
  std::size_t face = 0;
};

class RayCaster {
 public:
  explicit RayCaster(const TriangleMesh& mesh);
  /// Shares the exact backend's tree (no second build).
  explicit RayCaster(const ExactBackend& backend);

  /// Nearest intersection of the ray origin + t * direction, t >= 0 (direction need not be unit;
  /// it must be non-zero). Empty when the ray misses.
  std::optional<RayHit> first_hit(const Vector3& origin, const Vector3& direction) const;
  /// True if the open segment (a, b) shortened by `tolerance` at both ends hits the mesh.
  bool segment_blocked(const Vector3& a, const Vector3& b, double tolerance = 1e-9) const;

  const TriangleMesh& mesh() const;

 private:
  std::shared_ptr<const detail::MeshTree> tree_;
};

}  // namespace vtloc::geometry
