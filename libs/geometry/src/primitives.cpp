// Procedural meshes: boxes and elliptic solids of revolution.
#include "vtloc/geometry/primitives.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "vtloc/geometry/mesh_ops.h"

namespace vtloc::geometry {

TriangleMesh make_box(double sx, double sy, double sz) {
  if (!(sx > 0.0 && sy > 0.0 && sz > 0.0) || !std::isfinite(sx + sy + sz)) {
    throw std::invalid_argument("box sides must be positive and finite");
  }
  TriangleMesh m;
  // Vertex i has coordinate +s/2 on axis k when bit k of i is set.
  for (std::uint32_t i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1 ? 0.5 : -0.5) * sx, (i & 2 ? 0.5 : -0.5) * sy,
                            (i & 4 ? 0.5 : -0.5) * sz);
  }
  for (int axis = 0; axis < 3; ++axis) {
    const std::uint32_t bit = 1u << axis;
    const std::uint32_t u = 1u << ((axis + 1) % 3);
    const std::uint32_t v = 1u << ((axis + 2) % 3);
    for (std::uint32_t side : {0u, bit}) {
      // Corners in the order (0,0), (u), (u+v), (v): CCW around +axis by the cyclic axis order.
      std::array<std::uint32_t, 4> q{side, side | u, side | u | v, side | v};
      if (side == 0) std::swap(q[1], q[3]);  // the -axis face is traversed the other way
      m.faces.push_back({q[0], q[1], q[2]});
      m.faces.push_back({q[0], q[2], q[3]});
    }
  }
  return m;
}

TriangleMesh make_elliptic_revolution(const std::vector<ProfilePoint>& profile, double a, double b,
                                      int segments) {
  if (profile.size() < 2 || segments < 3 || !(a > 0.0 && b > 0.0)) {
    throw std::invalid_argument("revolution needs >= 2 profile points, >= 3 segments, a, b > 0");
  }
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (!(profile[i].r > 0.0) || (i > 0 && profile[i].z < profile[i - 1].z)) {
      throw std::invalid_argument("revolution profile needs r > 0 and non-decreasing z");
    }
  }
  const auto n = static_cast<std::uint32_t>(segments);
  TriangleMesh m;
  const auto bottom = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, profile.front().z);
  for (const auto& p : profile) {
    for (std::uint32_t j = 0; j < n; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / n;
      m.vertices.emplace_back(a * p.r * std::cos(phi), b * p.r * std::sin(phi), p.z);
    }
  }
  const auto top = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, profile.back().z);
  auto ring = [n](std::size_t i, std::uint32_t j) {
    return 1u + static_cast<std::uint32_t>(i) * n + (j % n);
  };
  for (std::uint32_t j = 0; j < n; ++j) {
    m.faces.push_back({bottom, ring(0, j + 1), ring(0, j)});  // bottom cap, normal -z
    for (std::size_t i = 0; i + 1 < profile.size(); ++i) {
      // Side trapezoid: along +phi then up gives an outward normal.
      m.faces.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
      m.faces.push_back({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
    }
    const std::size_t last = profile.size() - 1;
    m.faces.push_back({ring(last, j), ring(last, j + 1), top});  // top cap, normal +z
  }
  return m;
}

std::vector<ProfilePoint> bottle_profile() {
  const double h = 0.187;
  // Relative heights/radii of a squeeze-bottle silhouette: rounded foot, straight body,
  // shoulder, neck, wider cap.
  const std::vector<std::pair<double, double>> rel = {
      {0.0, 0.92},  {0.02, 1.0},  {0.55, 1.0},  {0.62, 0.95},  {0.70, 0.75}, {0.77, 0.50},
      {0.82, 0.36}, {0.90, 0.36}, {0.90, 0.42}, {0.985, 0.42}, {1.0, 0.38}};
  std::vector<ProfilePoint> out;
  for (const auto& [z, r] : rel) out.push_back({z * h, r});
  return out;
}

TriangleMesh make_bottle(int segments) {
  // Semi-axes give the 0.084 x 0.095 footprint at relative radius 1 (phi = 0 and pi/2 are
  // vertices whenever segments is a multiple of 4, so the bounding box is exact then).
  TriangleMesh m = make_elliptic_revolution(bottle_profile(), 0.042, 0.0475, segments);
  recenter_bounding_box(m);
  return m;
}

}  // namespace vtloc::geometry
