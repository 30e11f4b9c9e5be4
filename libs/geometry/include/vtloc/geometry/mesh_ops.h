#pragma once
// Measurements and whole-mesh transforms of a TriangleMesh (no file I/O, no CGAL).
#include <string>

#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::geometry {

/// Axis-aligned bounds of the vertices actually used by faces (empty box for an empty mesh).
Eigen::AlignedBox3d bounding_box(const TriangleMesh& mesh);
/// Sum of the triangle areas.
double surface_area(const TriangleMesh& mesh);
/// Signed enclosed volume by the divergence theorem; positive for a closed, outward-CCW mesh.
double signed_volume(const TriangleMesh& mesh);
/// Area of one face.
double face_area(const TriangleMesh& mesh, std::size_t face);
/// Unit normal of one face (CCW seen from outside points outwards); zero for a degenerate face.
Vector3 face_normal(const TriangleMesh& mesh, std::size_t face);
/// True when every undirected edge is shared by exactly two faces that traverse it in opposite
/// directions (closed, consistently oriented 2-manifold edges).
bool is_closed_and_oriented(const TriangleMesh& mesh);

/// Multiply all vertex coordinates by s (> 0).
void scale_mesh(TriangleMesh& mesh, double s);
/// Uniform scale so that the largest bounding-box side equals `largest_dimension`.
void rescale_to_largest_dimension(TriangleMesh& mesh, double largest_dimension);
/// Translate so that the bounding-box centre is the origin; returns the applied translation.
Vector3 recenter_bounding_box(TriangleMesh& mesh);
/// Apply a rigid pose to every vertex (object frame -> pose's frame).
TriangleMesh transformed(const TriangleMesh& mesh, const Pose& pose);
/// Concatenate two meshes (faces of b re-indexed after a's vertices).
TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b);

/// Throws std::invalid_argument naming `what` (e.g. the file) and the first problem found:
/// no faces, non-finite vertex, index out of range, or zero total area.
void validate_mesh(const TriangleMesh& mesh, const std::string& what);
/// Removes faces whose area is below `relative_epsilon` * (bounding-box diagonal)^2 and faces
/// with repeated indices; returns how many were removed.
std::size_t remove_degenerate_faces(TriangleMesh& mesh, double relative_epsilon = 1e-14);

}  // namespace vtloc::geometry
