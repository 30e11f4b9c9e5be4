#pragma once
// Mesh files: loading (assimp: OFF, OBJ, PLY, STL, ...) with validation, and OFF/PLY writing.
#include <optional>
#include <string>

#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::geometry {

struct MeshLoadOptions {
  double scale = 1.0;                       // uniform factor applied first (e.g. 0.001 for mm)
  std::optional<double> largest_dimension;  // then rescale so the largest bbox side is this (m)
  bool recenter = false;                    // finally move the bounding-box centre to the origin
};

/// Loads a triangle mesh (polygons are triangulated, bit-identical vertices joined, node
/// transforms applied, all meshes of the file merged). OFF is read by a strict double-precision
/// parser of ours; other formats (OBJ, PLY, STL, ...) by assimp. Throws std::runtime_error naming
/// the file and the problem: unreadable/unknown format, non-triangle primitives (points, lines), no
/// faces, non-finite coordinates, indices out of range, zero total area. Degenerate (zero-area)
/// faces are dropped.
TriangleMesh load_mesh(const std::string& path, const MeshLoadOptions& options = {});

/// Writes OFF (".off") or ASCII PLY (".ply") depending on the extension, with full precision.
/// Throws std::runtime_error on other extensions or I/O failure.
void save_mesh(const TriangleMesh& mesh, const std::string& path);

}  // namespace vtloc::geometry
