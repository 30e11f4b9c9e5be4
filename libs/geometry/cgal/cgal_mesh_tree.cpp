// The AABB tree over the mesh triangles (one of the two CGAL units), answering closest-point
// queries (ExactBackend), ray queries (RayCaster) and the ray traversals of winding numbers.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "pseudo_normals.h"
#include "surface_check.h"
#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/mesh_ops.h"
#include "vtloc/geometry/ray_caster.h"
#include "winding_number.h"

namespace vtloc::geometry {
namespace detail {

using K = CGAL::Simple_cartesian<double>;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

struct MeshTree {
  explicit MeshTree(const TriangleMesh& m)
      : mesh(validated(m)), closed(is_closed_and_oriented(m)), normals(m), box(bounding_box(m)) {
    if (closed) {
      const SurfaceCheck check = check_surface(mesh);
      self_intersecting = check.self_intersecting;
      rule = self_intersecting || !check.vertex_manifold ? SignRule::winding_number
                                                         : SignRule::pseudo_normals;
    }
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
  void require_closed() const {
    if (!closed)
      throw std::logic_error("signed distance needs a closed, consistently oriented mesh");
  }

  // Signed crossings of the ray q + t d, t > 0, sorted by t; false when the ray grazes an edge.
  bool crossings(const Vector3& q, const Vector3& d,
                 std::vector<std::pair<double, int>>& out) const {
    thread_local std::vector<Triangles::const_iterator> hits;
    hits.clear();
    out.clear();
    tree.all_intersected_primitives(K::Ray_3(point(q), K::Vector_3(d.x(), d.y(), d.z())),
                                    std::back_inserter(hits));
    for (const auto it : hits) {
      const auto& f = mesh.faces[face_of(it)];
      const RayCrossing c =
          ray_crossing(q, d, mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]);
      if (c.kind == Crossing::ambiguous) return false;
      if (c.kind != Crossing::none) out.emplace_back(c.t, c.kind == Crossing::leaving ? 1 : -1);
    }
    std::sort(out.begin(), out.end());
    return true;
  }

  int winding(const Vector3& q) const {
    if (!box.contains(q)) return 0;  // a closed surface winds around no point outside its box
    thread_local std::vector<std::pair<double, int>> found;
    for (const auto& d : kWindingDirections) {
      if (!crossings(q, Vector3(d[0], d[1], d[2]), found)) continue;
      int w = 0;
      for (const auto& c : found) w += c.second;
      return w;
    }
    return solid_angle_winding_number(mesh, q);
  }

  TriangleMesh mesh;
  bool closed;
  bool self_intersecting = false;
  SignRule rule = SignRule::none;
  PseudoNormals normals;
  Eigen::AlignedBox3d box;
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
  tree_->require_closed();
  if (tree_->rule == SignRule::winding_number) return tree_->winding(query) != 0 ? -1.0 : 1.0;
  return tree_->normals.sign(tree_->mesh, face, c, query) < 0.0 ? -1.0 : 1.0;
}

bool ExactBackend::self_intersecting() const { return tree_->self_intersecting; }

SignRule ExactBackend::sign_rule() const { return tree_->rule; }

int ExactBackend::winding_number(const Vector3& query) const {
  tree_->require_closed();
  return tree_->winding(query);
}

void ExactBackend::winding_numbers_along_x(const Vector3& start, double step,
                                           std::span<int> out) const {
  tree_->require_closed();
  if (out.empty()) return;
  thread_local std::vector<std::pair<double, int>> found;
  if (!tree_->crossings(start, Vector3::UnitX(), found)) {
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i] = tree_->winding(start + step * static_cast<double>(i) * Vector3::UnitX());
    }
    return;
  }
  int w = tree_->winding(start);
  std::size_t next = 0;  // first crossing not yet passed
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double t = step * static_cast<double>(i);
    for (; next < found.size() && found[next].first < t; ++next) w += found[next].second;
    out[i] = w;
  }
}

ClosestPoint ExactBackend::closest(const Vector3& query) const {
  std::size_t face = 0;
  return closest(query, face);
}

bool ExactBackend::is_closed() const { return tree_->closed; }

ClosestPoint ExactBackend::closest_signed(const Vector3& query, double& signed_distance) const {
  tree_->require_closed();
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
