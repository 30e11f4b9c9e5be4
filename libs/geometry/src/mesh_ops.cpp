// Whole-mesh measurements and transforms.
#include "vtloc/geometry/mesh_ops.h"

#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace vtloc::geometry {
namespace {

const Vector3& vertex(const TriangleMesh& m, std::size_t f, int k) {
  return m.vertices[m.faces[f][static_cast<std::size_t>(k)]];
}

}  // namespace

Eigen::AlignedBox3d bounding_box(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;  // starts empty
  for (const auto& f : mesh.faces) {
    for (auto i : f) box.extend(mesh.vertices[i]);
  }
  return box;
}

double face_area(const TriangleMesh& mesh, std::size_t f) {
  const Vector3& a = vertex(mesh, f, 0);
  return 0.5 * (vertex(mesh, f, 1) - a).cross(vertex(mesh, f, 2) - a).norm();
}

Vector3 face_normal(const TriangleMesh& mesh, std::size_t f) {
  const Vector3& a = vertex(mesh, f, 0);
  const Vector3 n = (vertex(mesh, f, 1) - a).cross(vertex(mesh, f, 2) - a);
  const double len = n.norm();
  return len > 0.0 ? Vector3(n / len) : Vector3::Zero();
}

double surface_area(const TriangleMesh& mesh) {
  double area = 0.0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) area += face_area(mesh, f);
  return area;
}

double signed_volume(const TriangleMesh& mesh) {
  // Sum of signed tetrahedra (origin, a, b, c); relative to the bbox centre for less rounding.
  const Vector3 o =
      mesh.faces.empty() ? Vector3(Vector3::Zero()) : Vector3(bounding_box(mesh).center());
  double six_v = 0.0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    six_v += (vertex(mesh, f, 0) - o).dot((vertex(mesh, f, 1) - o).cross(vertex(mesh, f, 2) - o));
  }
  return six_v / 6.0;
}

bool is_closed_and_oriented(const TriangleMesh& mesh) {
  // Count directed edges; a closed oriented mesh has each directed edge once and its reverse once.
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(mesh.faces.size() * 3);
  auto key = [](std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(a) << 32) | b;
  };
  for (const auto& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) ++directed[key(f[k], f[(k + 1) % 3])];
  }
  for (const auto& [k, count] : directed) {
    if (count != 1) return false;
    const auto a = static_cast<std::uint32_t>(k >> 32);
    const auto b = static_cast<std::uint32_t>(k & 0xffffffffu);
    const auto it = directed.find(key(b, a));
    if (it == directed.end() || it->second != 1) return false;
  }
  return !mesh.faces.empty();
}

void scale_mesh(TriangleMesh& mesh, double s) {
  if (!(s > 0.0) || !std::isfinite(s)) {
    throw std::invalid_argument("mesh scale must be positive and finite");
  }
  for (auto& v : mesh.vertices) v *= s;
}

void rescale_to_largest_dimension(TriangleMesh& mesh, double largest_dimension) {
  if (!(largest_dimension > 0.0) || !std::isfinite(largest_dimension)) {
    throw std::invalid_argument("largest dimension must be positive and finite");
  }
  const double current = bounding_box(mesh).sizes().maxCoeff();
  if (!(current > 0.0)) throw std::invalid_argument("cannot rescale a mesh of zero extent");
  scale_mesh(mesh, largest_dimension / current);
}

Vector3 recenter_bounding_box(TriangleMesh& mesh) {
  if (mesh.faces.empty()) return Vector3::Zero();
  const Vector3 shift = -bounding_box(mesh).center();
  for (auto& v : mesh.vertices) v += shift;
  return shift;
}

TriangleMesh transformed(const TriangleMesh& mesh, const Pose& pose) {
  TriangleMesh out = mesh;
  for (auto& v : out.vertices) v = pose.transform(v);
  return out;
}

TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh out = a;
  const auto offset = static_cast<std::uint32_t>(a.vertices.size());
  out.vertices.insert(out.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto f : b.faces) {
    for (auto& i : f) i += offset;
    out.faces.push_back(f);
  }
  return out;
}

void validate_mesh(const TriangleMesh& mesh, const std::string& what) {
  if (mesh.vertices.empty() || mesh.faces.empty()) {
    throw std::invalid_argument(what + ": mesh is empty (" + std::to_string(mesh.vertices.size()) +
                                " vertices, " + std::to_string(mesh.faces.size()) + " faces)");
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite()) {
      throw std::invalid_argument(what + ": vertex " + std::to_string(i) +
                                  " has a non-finite coordinate");
    }
  }
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    for (auto i : mesh.faces[f]) {
      if (i >= mesh.vertices.size()) {
        throw std::invalid_argument(what + ": face " + std::to_string(f) + " uses vertex " +
                                    std::to_string(i) + " but there are only " +
                                    std::to_string(mesh.vertices.size()) + " vertices");
      }
    }
  }
  if (!(surface_area(mesh) > 0.0)) {
    throw std::invalid_argument(what + ": all faces are degenerate (zero total area)");
  }
}

std::size_t remove_degenerate_faces(TriangleMesh& mesh, double relative_epsilon) {
  const double diag2 = bounding_box(mesh).sizes().squaredNorm();
  const double min_area = relative_epsilon * diag2;
  std::size_t kept = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    if (!repeated && face_area(mesh, f) > min_area) mesh.faces[kept++] = t;
  }
  const std::size_t removed = mesh.faces.size() - kept;
  mesh.faces.resize(kept);
  return removed;
}

}  // namespace vtloc::geometry
