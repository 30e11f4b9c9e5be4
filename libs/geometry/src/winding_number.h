#pragma once
// Winding numbers of closed, consistently oriented meshes, the sign rule that holds when faces
// cross each other (where pseudo-normals fail). Off the surface the winding number is an integer:
// the signed count of crossings of any ray from the query to infinity (+1 leaving through a
// face, i.e. along its outward normal, -1 entering), and also the sum of the faces' solid angles
// over 4π. Internal to libs/geometry; the ray traversal lives with the AABB tree (CGAL unit).
#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::geometry::detail {

enum class Crossing { none, entering, leaving, ambiguous };

struct RayCrossing {
  Crossing kind = Crossing::none;
  double t = 0.0;  // ray parameter of the crossing (q + t d), when kind is entering or leaving
};

/// How the ray q + t d (t > 0) meets triangle (a, b, c), counter-clockwise seen from outside.
/// `ambiguous` when the ray grazes an edge or a vertex, or q lies in the triangle's plane at the
/// crossing, to within a relative tolerance: then the count along this ray cannot be trusted.
RayCrossing ray_crossing(const Vector3& q, const Vector3& d, const Vector3& a, const Vector3& b,
                         const Vector3& c);

/// Winding number by the faces' solid angles (Van Oosterom & Strackee), rounded to an integer:
/// O(faces), robust everywhere off the surface; the fallback when every ray is ambiguous.
int solid_angle_winding_number(const TriangleMesh& mesh, const Vector3& q);

/// A few fixed directions in general position (not along axes or diagonals).
inline constexpr double kWindingDirections[][3] = {
    {0.5773, 0.5871, 0.5675},   {-0.3121, 0.8113, -0.4942}, {0.7071, -0.1234, -0.6963},
    {-0.6479, -0.4417, 0.6205}, {0.2311, -0.8873, 0.3992},  {-0.8123, 0.2719, -0.5161}};

}  // namespace vtloc::geometry::detail
