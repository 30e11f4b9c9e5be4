#pragma once
// Exact nearest-point queries: a CGAL AABB tree over the triangles (CGAL stays in the .cpp).
// The tree and its distance-acceleration structure are built in the constructor, so all const
// member functions are safe to call concurrently.
#include <memory>
#include <span>

#include "vtloc/geometry/nearest_point.h"
#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::geometry {

namespace detail {
struct MeshTree;  // CGAL tree + mesh + pseudo-normals, shared with RayCaster
}

/// How a closed mesh's inside/outside sign is decided.
enum class SignRule {
  none,            // open (or inconsistently oriented) mesh: no inside/outside
  pseudo_normals,  // closed and free of self-intersections: angle-weighted pseudo-normals at the
                   // closest point (Baerentzen & Aanaes), exact and cheap
  winding_number,  // closed but self-intersecting (or with a pinched vertex), where pseudo-normals
                   // fail: inside where the generalised winding number is non-zero
};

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
  /// `face`, by sign_rule(). Throws std::logic_error if !is_closed().
  double side(const Vector3& query, const Vector3& c, std::size_t face) const;

  /// True when the mesh is closed and consistently oriented, so inside/outside is defined.
  bool is_closed() const;
  /// Checked once, at construction (CGAL Polygon Mesh Processing), for closed meshes only:
  /// true when two faces that are not neighbours intersect. False for open meshes.
  bool self_intersecting() const;
  SignRule sign_rule() const;
  /// Generalised winding number of a closed mesh at `query` (an integer off the surface; 0
  /// outside): the signed count of surface crossings along a ray (AABB tree), retried in other
  /// directions when the ray grazes an edge, solid angles as the last resort. Throws
  /// std::logic_error if !is_closed().
  int winding_number(const Vector3& query) const;
  /// winding_number(start + i·step·x̂) for i < out.size(), from one ray along x (falls back to
  /// one query per point when that ray grazes an edge). For building grids.
  void winding_numbers_along_x(const Vector3& start, double step, std::span<int> out) const;
  /// Signed distance (negative inside), with the sign by sign_rule(). Throws std::logic_error
  /// if !is_closed().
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
