#include "model_edges.h"

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace vtloc::viewer {

namespace {

/// Per vertex, the index of the first vertex at the same place (to the micrometre): meshes whose
/// faces do not share vertices still have their edges shared.
std::vector<int> welded(const std::vector<geometry::Vector3>& vertices) {
  std::map<std::array<long long, 3>, int> first;
  std::vector<int> id(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    std::array<long long, 3> key;
    for (int k = 0; k < 3; ++k)
      key[static_cast<std::size_t>(k)] = std::llround(vertices[i][k] * 1e6);
    id[i] = first.emplace(key, static_cast<int>(i)).first->second;
  }
  return id;
}

}  // namespace

std::vector<Edge> feature_edges(const geometry::TriangleMesh& mesh, double crease_deg) {
  const std::vector<int> id = welded(mesh.vertices);
  // Undirected edge (smaller vertex index first) -> the normals of the faces that use it.
  std::map<std::pair<int, int>, std::vector<geometry::Vector3>> faces_of;
  for (const auto& f : mesh.faces) {
    const geometry::Vector3& a = mesh.vertices[static_cast<std::size_t>(f[0])];
    const geometry::Vector3& b = mesh.vertices[static_cast<std::size_t>(f[1])];
    const geometry::Vector3& c = mesh.vertices[static_cast<std::size_t>(f[2])];
    const geometry::Vector3 n = (b - a).cross(c - a);
    if (!(n.norm() > 0)) continue;  // degenerate: no direction to compare
    for (int k = 0; k < 3; ++k) {
      const int i = id[f[static_cast<std::size_t>(k)]],
                j = id[f[static_cast<std::size_t>((k + 1) % 3)]];
      faces_of[{std::min(i, j), std::max(i, j)}].push_back(n.normalized());
    }
  }
  const double cos_crease = std::cos(crease_deg * std::numbers::pi / 180.0);
  std::vector<Edge> edges;
  for (const auto& [ends, normals] : faces_of) {
    bool feature = normals.size() != 2;  // boundary (1) or non-manifold (3+)
    if (!feature) feature = normals[0].dot(normals[1]) < cos_crease;
    if (feature)
      edges.push_back({mesh.vertices[static_cast<std::size_t>(ends.first)],
                       mesh.vertices[static_cast<std::size_t>(ends.second)]});
  }
  return edges;
}

}  // namespace vtloc::viewer
