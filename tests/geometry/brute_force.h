#pragma once
// Independent brute-force references for the geometry tests (no library code used).
#include <algorithm>
#include <limits>
#include <optional>

#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::geometry::test {

inline Vector3 closest_on_segment(const Vector3& p, const Vector3& a, const Vector3& b) {
  const Vector3 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return a + t * d;
}

// Plane projection if it falls inside the triangle, else the best of the three edges.
inline Vector3 closest_on_triangle(const Vector3& p, const Vector3& a, const Vector3& b,
                                   const Vector3& c) {
  const Vector3 n = (b - a).cross(c - a);
  const Vector3 proj = p - n * ((p - a).dot(n) / n.squaredNorm());
  const bool inside = n.dot((b - a).cross(proj - a)) >= 0 && n.dot((c - b).cross(proj - b)) >= 0 &&
                      n.dot((a - c).cross(proj - c)) >= 0;
  if (inside) return proj;
  Vector3 best = closest_on_segment(p, a, b);
  for (const Vector3& cand : {closest_on_segment(p, b, c), closest_on_segment(p, c, a)}) {
    if ((cand - p).squaredNorm() < (best - p).squaredNorm()) best = cand;
  }
  return best;
}

inline std::pair<Vector3, double> brute_closest(const TriangleMesh& m, const Vector3& p) {
  Vector3 best = Vector3::Zero();
  double best_d2 = std::numeric_limits<double>::infinity();
  for (const auto& f : m.faces) {
    const Vector3 c = closest_on_triangle(p, m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]);
    const double d2 = (c - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = c;
    }
  }
  return {best, best_d2};
}

// Moller-Trumbore ray/triangle intersection parameter.
inline std::optional<double> ray_triangle(const Vector3& o, const Vector3& d, const Vector3& a,
                                          const Vector3& b, const Vector3& c) {
  const Vector3 e1 = b - a, e2 = c - a, pv = d.cross(e2);
  const double det = e1.dot(pv);
  if (std::abs(det) < 1e-300) return std::nullopt;
  const Vector3 tv = o - a;
  const double u = tv.dot(pv) / det;
  if (u < 0 || u > 1) return std::nullopt;
  const Vector3 qv = tv.cross(e1);
  const double v = d.dot(qv) / det;
  if (v < 0 || u + v > 1) return std::nullopt;
  const double t = e2.dot(qv) / det;
  if (t < 0) return std::nullopt;
  return t;
}

inline std::optional<double> brute_first_hit(const TriangleMesh& m, const Vector3& o,
                                             const Vector3& d) {
  std::optional<double> best;
  for (const auto& f : m.faces) {
    const auto t = ray_triangle(o, d, m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]);
    if (t && (!best || *t < *best)) best = t;
  }
  return best;
}

// Inside test by ray parity, majority over three fixed irrational-ish directions.
inline bool brute_inside(const TriangleMesh& m, const Vector3& p) {
  const Vector3 dirs[3] = {Vector3(0.5773, 0.5871, 0.5675).normalized(),
                           Vector3(-0.3121, 0.8113, -0.4942).normalized(),
                           Vector3(0.7071, -0.1234, -0.6963).normalized()};
  int votes = 0;
  for (const Vector3& d : dirs) {
    int hits = 0;
    for (const auto& f : m.faces) {
      if (ray_triangle(p, d, m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]])) ++hits;
    }
    votes += hits % 2;
  }
  return votes >= 2;
}

// Winding number by signed ray crossings over all faces (+1 leaving along the outward normal,
// -1 entering), in three fixed directions; empty when they disagree (a ray grazing an edge).
inline std::optional<int> brute_winding(const TriangleMesh& m, const Vector3& p) {
  const Vector3 dirs[3] = {Vector3(0.4472, -0.3015, 0.8427).normalized(),
                           Vector3(-0.7303, 0.5477, 0.4082).normalized(),
                           Vector3(0.1925, 0.9623, -0.1925).normalized()};
  int w[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    for (const auto& f : m.faces) {
      const Vector3 &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
      if (ray_triangle(p, dirs[k], a, b, c)) w[k] += dirs[k].dot((b - a).cross(c - a)) > 0 ? 1 : -1;
    }
  }
  if (w[0] != w[1] || w[1] != w[2]) return std::nullopt;
  return w[0];
}

}  // namespace vtloc::geometry::test
