// Pseudo-normals for the inside/outside sign of distances.
#include "pseudo_normals.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace vtloc::geometry::detail {

PseudoNormals::PseudoNormals(const TriangleMesh& mesh)
    : face_(mesh.faces.size()),
      edge_(mesh.faces.size()),
      vertex_(mesh.vertices.size(), Vector3::Zero()) {
  std::unordered_map<std::uint64_t, Vector3> edge_sum;
  auto key = [](std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
  };
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    const Vector3 n = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                          .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]])
                          .normalized();
    face_[f] = n;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = t[k], a = t[(k + 1) % 3], b = t[(k + 2) % 3];
      const Vector3 e1 = (mesh.vertices[a] - mesh.vertices[v]).normalized();
      const Vector3 e2 = (mesh.vertices[b] - mesh.vertices[v]).normalized();
      vertex_[v] += std::acos(std::clamp(e1.dot(e2), -1.0, 1.0)) * n;
      // (Eigen vectors are not zero-initialised by operator[].)
      edge_sum.try_emplace(key(a, b), Vector3::Zero()).first->second += n;  // opposite corner k
    }
  }
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    for (int k = 0; k < 3; ++k) edge_[f][k] = edge_sum.at(key(t[(k + 1) % 3], t[(k + 2) % 3]));
  }
}

double PseudoNormals::sign(const TriangleMesh& mesh, std::size_t f, const Vector3& c,
                           const Vector3& q) const {
  const auto& t = mesh.faces[f];
  const Vector3& a = mesh.vertices[t[0]];
  const Vector3 e0 = mesh.vertices[t[1]] - a, e1 = mesh.vertices[t[2]] - a, p = c - a;
  // Barycentric coordinates (w0, w1, w2) of c; a coordinate ~0 puts c on the opposite edge.
  const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1);
  const double d20 = p.dot(e0), d21 = p.dot(e1);
  const double den = d00 * d11 - d01 * d01;
  const double w1 = (d11 * d20 - d01 * d21) / den;
  const double w2 = (d00 * d21 - d01 * d20) / den;
  const double w[3] = {1.0 - w1 - w2, w1, w2};
  constexpr double eps = 1e-9;
  int zeros = 0, zero_k = -1, nonzero_k = -1;
  for (int k = 0; k < 3; ++k) {
    if (w[k] < eps) {
      ++zeros;
      zero_k = k;
    } else {
      nonzero_k = k;
    }
  }
  Vector3 n;
  if (zeros == 0) {
    n = face_[f];
  } else if (zeros == 1) {
    n = edge_[f][zero_k];
  } else {
    n = vertex_[t[nonzero_k < 0 ? 0 : nonzero_k]];
  }
  const double s = (q - c).dot(n);
  return s > 0.0 ? 1.0 : (s < 0.0 ? -1.0 : 0.0);
}

}  // namespace vtloc::geometry::detail
