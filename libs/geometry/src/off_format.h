#pragma once
// Strict OFF reader (internal). assimp's OFF importer reads single precision and silently
// accepts out-of-range indices, so OFF, the format of the CGAL meshes, is parsed here.
#include <string>

#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::geometry::detail {

/// Parses an OFF file (OFF/COFF/NOFF/...: extra per-vertex or per-face values are ignored;
/// polygons are fan-triangulated). Throws std::runtime_error "mesh '<path>' line N: problem".
TriangleMesh read_off(const std::string& path);

}  // namespace vtloc::geometry::detail
