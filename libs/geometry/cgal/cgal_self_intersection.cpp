// CGAL Polygon Mesh Processing's self-intersection test on a TriangleMesh (see surface_check.h).
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <vector>

#include "surface_check.h"

namespace vtloc::geometry::detail {

SurfaceCheck check_surface(const TriangleMesh& mesh) {
  using K = CGAL::Simple_cartesian<double>;
  using Surface = CGAL::Surface_mesh<K::Point_3>;
  Surface surface;
  std::vector<Surface::Vertex_index> index;
  index.reserve(mesh.vertices.size());
  for (const Vector3& v : mesh.vertices) index.push_back(surface.add_vertex({v.x(), v.y(), v.z()}));
  SurfaceCheck out;
  for (const auto& f : mesh.faces) {
    if (surface.add_face(index[f[0]], index[f[1]], index[f[2]]) == Surface::null_face()) {
      out.vertex_manifold = false;
    }
  }
  out.self_intersecting = CGAL::Polygon_mesh_processing::does_self_intersect(surface);
  return out;
}

}  // namespace vtloc::geometry::detail
