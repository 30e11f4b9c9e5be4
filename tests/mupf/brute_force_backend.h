#pragma once
// Test-only nearest-point backend: exhaustive search over all triangles with the closest point on
// a triangle found by region classification (barycentric Voronoi regions). Independent of
// libs/geometry's backends, slow (O(faces) per query), exact.
#include <limits>
#include <string>

#include "vtloc/geometry/nearest_point.h"
#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::test {

inline geometry::Vector3 closest_on_triangle(const geometry::Vector3& p, const geometry::Vector3& a,
                                             const geometry::Vector3& b,
                                             const geometry::Vector3& c) {
  const geometry::Vector3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const geometry::Vector3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const geometry::Vector3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

class BruteForceBackend final : public geometry::NearestPointBackend {
 public:
  explicit BruteForceBackend(geometry::TriangleMesh mesh) : mesh_(std::move(mesh)) {}
  geometry::ClosestPoint closest(const geometry::Vector3& q) const override {
    geometry::ClosestPoint best;
    best.squared_distance = std::numeric_limits<double>::infinity();
    for (const auto& f : mesh_.faces) {
      const geometry::Vector3 c =
          closest_on_triangle(q, mesh_.vertices[f[0]], mesh_.vertices[f[1]], mesh_.vertices[f[2]]);
      const double d = (c - q).squaredNorm();
      if (d < best.squared_distance) best = {c, d};
    }
    return best;
  }
  std::string name() const override { return "brute_force"; }

 private:
  geometry::TriangleMesh mesh_;
};

}  // namespace vtloc::test
