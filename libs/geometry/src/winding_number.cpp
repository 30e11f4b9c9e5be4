// Ray crossings and solid angles for winding numbers (see winding_number.h).
#include "winding_number.h"

#include <cmath>
#include <numbers>

namespace vtloc::geometry::detail {

RayCrossing ray_crossing(const Vector3& q, const Vector3& d, const Vector3& a, const Vector3& b,
                         const Vector3& c) {
  // The ray's line passes through the triangle iff the three triple products d·(A×B), d·(B×C),
  // d·(C×A) (A = a − q, ...) share one sign; their sum is d·n with n = (b − a)×(c − a).
  constexpr double rel = 1e-10;
  const Vector3 pa = a - q, pb = b - q, pc = c - q;
  const double la = pa.norm(), lb = pb.norm(), lc = pc.norm(), ld = d.norm();
  const double s[3] = {d.dot(pa.cross(pb)), d.dot(pb.cross(pc)), d.dot(pc.cross(pa))};
  const double scale[3] = {ld * la * lb, ld * lb * lc, ld * lc * la};
  int pos = 0, neg = 0, zero = 0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(s[k]) <= rel * scale[k]) {
      ++zero;
    } else if (s[k] > 0.0) {
      ++pos;
    } else {
      ++neg;
    }
  }
  if (pos > 0 && neg > 0) return {};  // the line misses the triangle
  const Vector3 n = (b - a).cross(c - a);
  const double dn = d.dot(n), an = pa.dot(n);
  if (zero > 0) {
    // Through an edge or a vertex of the triangle's outline: behind the query it does not
    // matter, in front of it the count along this ray is unreliable.
    if (std::abs(dn) > rel * ld * n.norm() && an / dn < 0.0) return {};
    return {Crossing::ambiguous, 0.0};
  }
  const double t = an / dn;  // dn != 0: the three products share a strict sign
  if (std::abs(an) <= rel * la * n.norm()) return {Crossing::ambiguous, 0.0};  // q in the plane
  if (t <= 0.0) return {};
  return {dn > 0.0 ? Crossing::leaving : Crossing::entering, t};
}

int solid_angle_winding_number(const TriangleMesh& mesh, const Vector3& q) {
  double sum = 0.0;
  for (const auto& f : mesh.faces) {
    const Vector3 a = mesh.vertices[f[0]] - q, b = mesh.vertices[f[1]] - q,
                  c = mesh.vertices[f[2]] - q;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    sum += 2.0 * std::atan2(num, den);  // the triangle's signed solid angle
  }
  return static_cast<int>(std::lround(sum / (4.0 * std::numbers::pi)));
}

}  // namespace vtloc::geometry::detail
