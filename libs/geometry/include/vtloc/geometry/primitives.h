#pragma once
// Procedural closed meshes, centred at the origin, outward counter-clockwise faces.
#include <vector>

#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::geometry {

/// Axis-aligned box with side lengths sx, sy, sz: 8 vertices, 12 triangles.
TriangleMesh make_box(double sx, double sy, double sz);

/// One ring of a solid of revolution: height z and relative radius r (fraction of the semi-axes).
struct ProfilePoint {
  double z = 0.0;
  double r = 0.0;
};

/// Closed solid of revolution about z with an elliptic section of semi-axes (a, b) scaled by the
/// profile radius; `profile` goes bottom to top with strictly positive radii and non-decreasing
/// z; flat caps close both ends. Not recentred.
TriangleMesh make_elliptic_revolution(const std::vector<ProfilePoint>& profile, double a, double b,
                                      int segments);

/// Bottle-like solid (body, shoulder, neck, cap): bounding box 0.084 x 0.095 x 0.187 m, centred.
TriangleMesh make_bottle(int segments = 48);

/// The profile make_bottle uses (z in metres from the bottom, r relative to the semi-axes).
std::vector<ProfilePoint> bottle_profile();

}  // namespace vtloc::geometry
