#pragma once
// The edges of the object mesh drawn on camera images: its feature edges, those whose two faces
// meet at more than `crease_deg` (and boundary edges, which have one face). A box gives its 12
// edges (the diagonals that split its faces into triangles are flat, so left out); a smooth mesh
// gives its creases only. Silhouettes, which depend on the view, are not drawn.
#include <array>
#include <vector>

#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::viewer {

using Edge = std::array<geometry::Vector3, 2>;  // object frame

std::vector<Edge> feature_edges(const geometry::TriangleMesh& mesh, double crease_deg = 30.0);

}  // namespace vtloc::viewer
