#pragma once
// Exact nearest-point queries: a CGAL AABB tree over the triangles (CGAL stays in the .cpp).
// The tree and its distance-acceleration structure are built in the constructor, so all const
// member functions are safe to call concurrently.
#include <memory>

#include "vtloc/geometry/nearest_point.h"
#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::geometry {

namespace detail {
struct MeshTree;  // CGAL tree + mesh + pseudo-normals, shared with RayCaster
}

class ExactBackend final : public NearestPointBackend {
 public:
  /// The mesh must be valid (see validate_mesh); it is copied.
  explicit ExactBackend(const TriangleMesh& mesh);
  ~ExactBackend() override;
  ExactBackend(const ExactBackend&) = delete;
  ExactBackend& operator=(const ExactBackend&) = delete;

  ClosestPoint closest(const Vector3& query) const override;
  /// Closest point and the index of the face it lies on.
  ClosestPoint closest(const Vector3& query, std::size_t& face) const;
  std::string name() const override { return "exact"; }

  /// As closest(query, face), but the search starts from a known surface point on face
  /// `hint_face` (e.g. the answer for a nearby query): same distance, much faster for coherent
  /// query sequences such as grid rows.
  ClosestPoint closest_from_hint(const Vector3& query, const Vector3& hint_point,
                                 std::size_t hint_face, std::size_t& face) const;
  /// Inside/outside sign (+1 outside, -1 inside) of `query` given its closest point `c` on
  /// `face`. Throws std::logic_error if !is_closed().
  double side(const Vector3& query, const Vector3& c, std::size_t face) const;

  /// True when the mesh is closed and consistently oriented, so inside/outside is defined.
  bool is_closed() const;
  /// Signed distance (negative inside), with the sign from angle-weighted pseudo-normals at the
  /// closest point (exact for closed, oriented meshes). Throws std::logic_error if !is_closed().
  double signed_distance(const Vector3& query) const;
  /// Closest point plus signed distance in one query (same sign rule as signed_distance).
  ClosestPoint closest_signed(const Vector3& query, double& signed_distance) const;

  const TriangleMesh& mesh() const;
  std::shared_ptr<const detail::MeshTree> tree() const { return tree_; }

 private:
  std::shared_ptr<const detail::MeshTree> tree_;
};

/// The exact backend behind the generic interface.
std::unique_ptr<NearestPointBackend> make_exact_backend(const TriangleMesh& mesh);

}  // namespace vtloc::geometry
