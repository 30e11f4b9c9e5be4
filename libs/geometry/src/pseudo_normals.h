#pragma once
// Angle-weighted pseudo-normals (Baerentzen & Aanaes 2005): the sign of (q - c) . n, with n the
// pseudo-normal of the face, edge or vertex feature containing the closest point c, tells
// inside from outside for a closed, consistently oriented mesh. Internal to libs/geometry.
#include <vector>

#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::geometry::detail {

class PseudoNormals {
 public:
  explicit PseudoNormals(const TriangleMesh& mesh);
  /// +1 outside, -1 inside (0 only when q == c); c must be the closest point of q on `face`.
  double sign(const TriangleMesh& mesh, std::size_t face, const Vector3& c, const Vector3& q) const;

 private:
  std::vector<Vector3> face_;                 // unit face normals
  std::vector<std::array<Vector3, 3>> edge_;  // per face: edge opposite corner k
  std::vector<Vector3> vertex_;               // angle-weighted vertex normals
};

}  // namespace vtloc::geometry::detail
