#pragma once
// Whether a mesh's faces cross each other (CGAL Polygon Mesh Processing, in its own unit:
// cgal/cgal_self_intersection.cpp). Internal to libs/geometry.
#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::geometry::detail {

struct SurfaceCheck {
  bool vertex_manifold = true;     // every face could join a halfedge surface (no pinched vertex)
  bool self_intersecting = false;  // two faces that are not neighbours intersect
};

/// Tests the faces that form a halfedge surface (faces that cannot join it clear
/// vertex_manifold and are left out of the intersection test).
SurfaceCheck check_surface(const TriangleMesh& mesh);

}  // namespace vtloc::geometry::detail
