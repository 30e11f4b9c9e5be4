// The only translation unit with CGAL: an AABB tree over the mesh triangles, answering
// closest-point queries (ExactBackend) and ray queries (RayCaster).
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <stdexcept>

#include "pseudo_normals.h"
#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/mesh_ops.h"
#include "vtloc/geometry/ray_caster.h"

namespace vtloc::geometry {
namespace detail {

using K = CGAL::Simple_cartesian<double>;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

struct MeshTree {
  explicit MeshTree(const TriangleMesh& m)
      : mesh(validated(m)), closed(is_closed_and_oriented(m)), normals(m) {
    triangles.reserve(mesh.faces.size());
    for (const auto& f : mesh.faces) {
      triangles.emplace_back(point(mesh.vertices[f[0]]), point(mesh.vertices[f[1]]),
                             point(mesh.vertices[f[2]]));
    }
    tree.insert(triangles.cbegin(), triangles.cend());
    tree.build();
    // Builds the internal search structure now: later const queries then never mutate the tree.
    tree.accelerate_distance_queries();
  }
  static const TriangleMesh& validated(const TriangleMesh& m) {
    validate_mesh(m, "mesh of nearest-point backend");
    return m;
  }
  static K::Point_3 point(const Vector3& v) { return {v.x(), v.y(), v.z()}; }
  static Vector3 vec(const K::Point_3& p) { return {p.x(), p.y(), p.z()}; }
  std::size_t face_of(Triangles::const_iterator it) const {
    return static_cast<std::size_t>(it - triangles.cbegin());
  }

  TriangleMesh mesh;
  bool closed;
  PseudoNormals normals;
  Triangles triangles;
  Tree tree;
};

}  // namespace detail

ExactBackend::ExactBackend(const TriangleMesh& mesh)
    : tree_(std::make_shared<const detail::MeshTree>(mesh)) {}
ExactBackend::~ExactBackend() = default;

ClosestPoint ExactBackend::closest(const Vector3& query, std::size_t& face) const {
  const auto [p, id] = tree_->tree.closest_point_and_primitive(detail::MeshTree::point(query));
  face = tree_->face_of(id);
  ClosestPoint out;
  out.point = detail::MeshTree::vec(p);
  out.squared_distance = (query - out.point).squaredNorm();
  return out;
}

ClosestPoint ExactBackend::closest_from_hint(const Vector3& query, const Vector3& hint_point,
                                             std::size_t hint_face, std::size_t& face) const {
  if (hint_face >= tree_->triangles.size()) throw std::out_of_range("closest_from_hint: bad face");
  const auto hint =
      std::make_pair(detail::MeshTree::point(hint_point),
                     tree_->triangles.cbegin() + static_cast<std::ptrdiff_t>(hint_face));
  const auto [p, id] =
      tree_->tree.closest_point_and_primitive(detail::MeshTree::point(query), hint);
  face = tree_->face_of(id);
  ClosestPoint out;
  out.point = detail::MeshTree::vec(p);
  out.squared_distance = (query - out.point).squaredNorm();
  return out;
}

double ExactBackend::side(const Vector3& query, const Vector3& c, std::size_t face) const {
  if (!tree_->closed) {
    throw std::logic_error("signed distance needs a closed, consistently oriented mesh");
  }
  return tree_->normals.sign(tree_->mesh, face, c, query) < 0.0 ? -1.0 : 1.0;
}

ClosestPoint ExactBackend::closest(const Vector3& query) const {
  std::size_t face = 0;
  return closest(query, face);
}

bool ExactBackend::is_closed() const { return tree_->closed; }

ClosestPoint ExactBackend::closest_signed(const Vector3& query, double& signed_distance) const {
  if (!tree_->closed) {
    throw std::logic_error("signed distance needs a closed, consistently oriented mesh");
  }
  std::size_t face = 0;
  const ClosestPoint c = closest(query, face);
  signed_distance = side(query, c.point, face) * std::sqrt(c.squared_distance);
  return c;
}

double ExactBackend::signed_distance(const Vector3& query) const {
  double s = 0.0;
  closest_signed(query, s);
  return s;
}

const TriangleMesh& ExactBackend::mesh() const { return tree_->mesh; }

std::unique_ptr<NearestPointBackend> make_exact_backend(const TriangleMesh& mesh) {
  return std::make_unique<ExactBackend>(mesh);
}

RayCaster::RayCaster(const TriangleMesh& mesh)
    : tree_(std::make_shared<const detail::MeshTree>(mesh)) {}
RayCaster::RayCaster(const ExactBackend& backend) : tree_(backend.tree()) {}

std::optional<RayHit> RayCaster::first_hit(const Vector3& origin, const Vector3& direction) const {
  const double len = direction.norm();
  if (!(len > 0.0) || !std::isfinite(len)) throw std::invalid_argument("ray direction is zero");
  const Vector3 dir = direction / len;
  const detail::K::Ray_3 ray(detail::MeshTree::point(origin),
                             detail::K::Vector_3(dir.x(), dir.y(), dir.z()));
  const auto hit = tree_->tree.first_intersection(ray);
  if (!hit) return std::nullopt;
  Vector3 p;
  if (const auto* pt = boost::get<detail::K::Point_3>(&hit->first)) {
    p = detail::MeshTree::vec(*pt);
  } else if (const auto* seg = boost::get<detail::K::Segment_3>(&hit->first)) {
    // Ray lying in the triangle's plane: the nearer end of the overlap.
    const Vector3 a = detail::MeshTree::vec(seg->source()),
                  b = detail::MeshTree::vec(seg->target());
    p = (a - origin).squaredNorm() <= (b - origin).squaredNorm() ? a : b;
  } else {
    return std::nullopt;
  }
  RayHit out;
  out.point = p;
  out.distance = (p - origin).dot(dir);
  out.face = tree_->face_of(hit->second);
  return out;
}

bool RayCaster::segment_blocked(const Vector3& a, const Vector3& b, double tolerance) const {
  const Vector3 d = b - a;
  const double len = d.norm();
  if (len <= 2.0 * tolerance) return false;
  const Vector3 u = d / len;
  const detail::K::Segment_3 seg(detail::MeshTree::point(a + tolerance * u),
                                 detail::MeshTree::point(b - tolerance * u));
  return tree_->tree.do_intersect(seg);
}

const TriangleMesh& RayCaster::mesh() const { return tree_->mesh; }

}  // namespace vtloc::geometry
