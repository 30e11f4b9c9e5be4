// Grid backend against the exact backend and brute force: the stated distance bound with the
// cell size derived here from the options, the blend of independently computed node values,
// exact fallback outside, exactness in single-face regions, thread-count independence.
#include "vtloc/geometry/grid_backend.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <random>
#include <thread>

#include "test_util.h"
#include "vtloc/geometry/mesh_io.h"
#include "vtloc/geometry/mesh_ops.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/geometry/primitives.h"

namespace vtloc::geometry {
namespace {

TriangleMesh load_scaled(const std::string& name, double size) {
  MeshLoadOptions o;
  o.largest_dimension = size;
  o.recenter = true;
  return load_mesh(test::data_mesh(name), o);
}

// Random points within `band` of the surface: surface samples pushed along random directions.
std::vector<Vector3> near_surface(const TriangleMesh& m, int n, double band, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> face(0, m.faces.size() - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vector3> q;
  for (int i = 0; i < n; ++i) {
    const auto& f = m.faces[face(rng)];
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Vector3 p = m.vertices[f[0]] + a * (m.vertices[f[1]] - m.vertices[f[0]]) +
                      b * (m.vertices[f[2]] - m.vertices[f[0]]);
    q.push_back(p + band * u(rng) * Vector3(g(rng), g(rng), g(rng)).normalized());
  }
  return q;
}

// The node lattice GridOptions ask for, derived here and not read from the backend: the
// vertices' box grown by the margin, h = cell_size or (largest side) / (resolution - 1), as many
// whole cells as cover the box, centred on it.
struct Layout {
  Vector3 origin;
  double h;
  Eigen::Vector3i nodes;
  double bound;  // (sqrt(3)/2) h + 1e-6 of the largest grid side (the stated guarantee)
};
Layout expected_layout(const TriangleMesh& m, const GridOptions& o) {
  Vector3 lo = Vector3::Constant(INFINITY), hi = -lo;
  for (const auto& f : m.faces) {
    for (const auto i : f) {
      lo = lo.cwiseMin(m.vertices[i]);
      hi = hi.cwiseMax(m.vertices[i]);
    }
  }
  lo.array() -= o.margin;
  hi.array() += o.margin;
  const Vector3 size = hi - lo;
  Layout l;
  l.h = o.cell_size > 0.0 ? o.cell_size : size.maxCoeff() / (o.resolution - 1);
  Vector3 cells;
  for (int k = 0; k < 3; ++k) cells[k] = std::ceil(size[k] / l.h);
  l.nodes = cells.cast<int>().array() + 1;
  l.origin = 0.5 * (lo + hi) - 0.5 * l.h * cells;
  l.bound = 0.5 * std::sqrt(3.0) * l.h + 1e-6 * l.h * cells.maxCoeff();
  return l;
}

// The backend's lattice and bound are the ones the options ask for.
void expect_layout(const GridBackend& grid, const Layout& l) {
  EXPECT_NEAR(grid.cell_size(), l.h, 1e-15 * l.h);
  EXPECT_EQ(grid.node_counts(), l.nodes);
  EXPECT_LT((grid.bounds().min() - l.origin).norm(), 1e-12);
  EXPECT_NEAR(grid.distance_error_bound(), l.bound, 1e-12 * l.bound);
}

struct Stats {
  double max_distance_error = 0.0;
  double mean_point_error = 0.0;
};

// |d_grid - d_exact| within the bound derived from the options, for every query in the grid.
Stats check_bound(const GridBackend& grid, const GridOptions& options,
                  const std::vector<Vector3>& queries) {
  const Layout layout = expected_layout(grid.exact().mesh(), options);
  expect_layout(grid, layout);
  Stats st;
  int inside = 0, exceeding = 0;
  for (const Vector3& q : queries) {
    const ClosestPoint e = grid.exact().closest(q);
    const ClosestPoint c = grid.closest(q);
    if (!grid.in_grid(q)) continue;
    ++inside;
    const double err = std::abs(std::sqrt(c.squared_distance) - std::sqrt(e.squared_distance));
    if (err > layout.bound) ++exceeding;
    EXPECT_NEAR(c.squared_distance, (c.point - q).squaredNorm(), 1e-12);
    st.max_distance_error = std::max(st.max_distance_error, err);
    st.mean_point_error += (c.point - e.point).norm();
  }
  EXPECT_EQ(exceeding, 0) << "of " << inside << " queries exceed the bound " << layout.bound
                          << " m (worst " << st.max_distance_error << " m)";
  EXPECT_GT(inside, static_cast<int>(queries.size()) * 9 / 10);
  st.mean_point_error /= std::max(inside, 1);
  return st;
}

TEST(GridBackend, BoxWithinBoundAndExactOnFaces) {
  GridOptions opt;
  opt.resolution = 24;
  opt.margin = 0.03;
  const GridBackend grid(make_box(0.24, 0.17, 0.055), opt);
  EXPECT_TRUE(grid.is_signed());
  EXPECT_EQ(grid.name(), "grid");
  const Stats st = check_bound(grid, opt, near_surface(grid.exact().mesh(), 5000, 0.03, 21));
  RecordProperty("box_max_distance_error_m", std::to_string(st.max_distance_error));
  RecordProperty("box_mean_point_error_m", std::to_string(st.mean_point_error));
  // Points over the middle of the top face: single-face region, interpolation is exact.
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> ux(-0.06, 0.06), uy(-0.03, 0.03), uz(-0.02, 0.02);
  for (int i = 0; i < 500; ++i) {
    const Vector3 q(ux(rng), uy(rng), 0.0275 + 0.005 + std::abs(uz(rng)));
    const ClosestPoint c = grid.closest(q);
    const ClosestPoint e = grid.exact().closest(q);
    EXPECT_LT((c.point - e.point).norm(), 1e-6) << q.transpose();
  }
}

TEST(GridBackend, MeshesWithinBound) {
  for (const auto& [name, res] : {std::pair{"elephant.off", 28}, std::pair{"bunny00.off", 20}}) {
    GridOptions opt;
    opt.resolution = res;
    opt.margin = 0.02;
    const GridBackend grid(load_scaled(name, 0.2), opt);
    EXPECT_TRUE(grid.is_signed()) << name;
    const Stats st = check_bound(grid, opt, near_surface(grid.exact().mesh(), 3000, 0.02, 23));
    RecordProperty(std::string(name) + "_max_distance_error_m",
                   std::to_string(st.max_distance_error));
    RecordProperty(std::string(name) + "_mean_point_error_m", std::to_string(st.mean_point_error));
  }
}

// The accuracy suite's meshes (the thesis box, the elephant and the self-intersecting cow) at the
// tools' 3 mm cells (a 3 cm margin instead of 12 cm: the nodes near the surface are the same
// kind). Issue 12: with pseudo-normal signs, 198 of 120,788 cow queries within 1 cm exceeded the
// bound (worst 9.43 mm).
TEST(GridBackend, AccuracyMeshesWithinBoundAtToolCells) {
  for (const std::string name : {"thesis_box", "elephant", "cow"}) {
    const TriangleMesh mesh =
        is_preset(name) ? make_preset(name) : resolve_object(test::data_mesh(name + ".off"), 0.2);
    GridOptions opt;
    opt.cell_size = 0.003;
    opt.margin = 0.03;
    const GridBackend grid(mesh, opt);
    EXPECT_TRUE(grid.is_signed()) << name;
    SCOPED_TRACE(name);
    const auto queries = near_surface(grid.exact().mesh(), 20000, 0.01, 33);
    check_bound(grid, opt, queries);
    const double bound = expected_layout(mesh, opt).bound;
    int wrong = 0;
    for (const Vector3& q : queries) {
      if (std::abs(grid.signed_distance(q) - grid.exact().signed_distance(q)) > bound) ++wrong;
    }
    EXPECT_EQ(wrong, 0) << "signed distances off by more than the bound";
  }
}

TEST(GridBackend, UnsignedGridForOpenMeshWithinBound) {
  TriangleMesh open = make_bottle(16);
  open.faces.resize(open.faces.size() - 16);  // remove the top cap
  GridOptions opt;
  opt.resolution = 20;
  opt.margin = 0.02;
  const GridBackend grid(open, opt);
  EXPECT_FALSE(grid.is_signed());
  EXPECT_THROW(grid.signed_distance(Vector3::Zero()), std::logic_error);
  check_bound(grid, opt, near_surface(open, 2000, 0.02, 24));
}

TEST(GridBackend, SignedDistanceWithinBound) {
  GridOptions opt;
  opt.resolution = 20;
  const GridBackend grid(make_bottle(24), opt);
  const double bound = expected_layout(grid.exact().mesh(), opt).bound;
  for (const Vector3& q : near_surface(grid.exact().mesh(), 2000, 0.02, 25)) {
    EXPECT_NEAR(grid.signed_distance(q), grid.exact().signed_distance(q), bound);
  }
}

TEST(GridBackend, OutsideGridMatchesExactExactly) {
  GridOptions opt;
  opt.resolution = 16;
  opt.margin = 0.01;
  const GridBackend grid(make_bottle(24), opt);
  const Eigen::AlignedBox3d b = grid.bounds();
  std::mt19937_64 rng(26);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  int outside = 0;
  for (int i = 0; i < 500; ++i) {
    const Vector3 q(u(rng), u(rng), u(rng));
    if (b.contains(q)) continue;
    ++outside;
    EXPECT_FALSE(grid.in_grid(q));
    const ClosestPoint c = grid.closest(q), e = grid.exact().closest(q);
    EXPECT_EQ(c.point, e.point);
    EXPECT_EQ(c.squared_distance, e.squared_distance);
    EXPECT_EQ(grid.squared_distance(q), e.squared_distance);
  }
  EXPECT_GT(outside, 400);
  // Non-finite queries are never looked up in the grid.
  EXPECT_FALSE(grid.in_grid(Vector3(NAN, 0, 0)));
}

// The clamped far field: a query outside the grid gets the grid's closest point of its clamp
// onto the grid box (derived here from the bounds), so its distance is an upper bound of the
// exact one (up to the grid's bound) whose relative error falls with the distance; the fused
// kernel and signed_distance answer the same.
TEST(GridBackend, ClampedFarFieldAnswersAtTheClampedQuery) {
  GridOptions opt;
  opt.resolution = 24;
  opt.margin = 0.02;
  opt.far_field = FarField::clamped;
  const GridBackend grid(make_bottle(24), opt);
  ASSERT_EQ(grid.far_field(), FarField::clamped);
  const Eigen::AlignedBox3d b = grid.bounds();
  const double bound = grid.distance_error_bound();
  std::mt19937_64 rng(27);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> radius(0.05, 1.0);
  double worst_far_ratio = 0.0;
  std::vector<Vector3> queries;
  for (int i = 0; i < 500; ++i) {
    const Vector3 q = b.center() + radius(rng) * Vector3(g(rng), g(rng), g(rng)).normalized();
    if (b.contains(q)) continue;
    queries.push_back(q);
    EXPECT_FALSE(grid.in_grid(q));
    const Vector3 clamped = q.cwiseMax(b.min()).cwiseMin(b.max());
    const ClosestPoint at_clamp = grid.closest(clamped);
    const ClosestPoint c = grid.closest(q);
    EXPECT_LT((c.point - at_clamp.point).norm(), 1e-12);
    EXPECT_NEAR(c.squared_distance, (q - c.point).squaredNorm(), 1e-12);
    const double d = std::sqrt(c.squared_distance);
    const double exact = std::sqrt(grid.exact().closest(q).squared_distance);
    EXPECT_GE(d, exact - bound);
    EXPECT_NEAR(grid.signed_distance(q), d, 1e-12);
    if (exact > 0.5) worst_far_ratio = std::max(worst_far_ratio, d / exact - 1.0);
  }
  ASSERT_GT(queries.size(), 400u);
  EXPECT_GT(worst_far_ratio, 0.0);   // it is an approximation...
  EXPECT_LT(worst_far_ratio, 0.05);  // ...within 5 % half a metre away
  // The filter's fused kernel, at a rotated pose, answers the same up to float rounding.
  Pose pose;
  pose.position = Vector3(0.1, -0.2, 0.05);
  pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()));
  std::vector<Vector3> root;
  for (const Vector3& q : queries) root.push_back(pose.transform(q));
  std::vector<double> h(3 * root.size()), sq(root.size());
  grid.closest_from_poses({&pose, 1}, root, h.data(), 3 * root.size(), sq.data(), root.size());
  for (std::size_t i = 0; i < root.size(); ++i) {
    const ClosestPoint c = grid.closest(queries[i]);
    EXPECT_LT((Vector3(h[3 * i], h[3 * i + 1], h[3 * i + 2]) - pose.transform(c.point)).norm(),
              1e-9);
    EXPECT_NEAR(sq[i], c.squared_distance, 1e-9);
  }
}

TEST(GridBackend, BatchEqualsSingleAndOptionsValidated) {
  GridOptions opt;
  opt.cell_size = 0.01;
  const GridBackend grid(make_box(0.1, 0.1, 0.1), opt);
  expect_layout(grid, expected_layout(grid.exact().mesh(), opt));
  EXPECT_TRUE(grid.bounds().contains(Vector3::Constant(0.09)));
  const auto q = near_surface(grid.exact().mesh(), 200, 0.06, 27);
  std::vector<ClosestPoint> out(q.size());
  grid.closest_batch(q, out);
  for (std::size_t i = 0; i < q.size(); ++i) EXPECT_EQ(out[i].point, grid.closest(q[i]).point);
  GridOptions bad;
  bad.resolution = 1;
  EXPECT_THROW(GridBackend(make_box(1, 1, 1), bad), std::invalid_argument);
  bad = GridOptions{};
  bad.margin = -1;
  EXPECT_THROW(GridBackend(make_box(1, 1, 1), bad), std::invalid_argument);
}

// Analytic signed distance and closest point of the box make_box(2e) (axis-aligned, centred).
std::pair<Vector3, double> box_closest(const Vector3& e, const Vector3& q) {
  const Vector3 d = q.cwiseAbs() - e;
  if (d.maxCoeff() > 0.0) {
    const Vector3 c = q.cwiseMax(-e).cwiseMin(e);
    return {c, (q - c).norm()};
  }
  int k = 0;
  d.maxCoeff(&k);  // the nearest face
  Vector3 c = q;
  c[k] = q[k] < 0.0 ? -e[k] : e[k];
  return {c, d[k]};
}

// closest() against a trilinear blend, computed here, of node values computed here (the
// analytic offset to the closest point and signed distance of a rotated box at each node of
// the expected lattice), where the blend is not the exact answer (near edges and corners, where
// every fraction matters).
TEST(GridBackend, BlendOfIndependentNodeValues) {
  const Vector3 e(0.12, 0.085, 0.0275);
  const Pose pose = Pose::from_euler_zyx(Vector3(0.01, -0.02, 0.005), 0.4, -0.3, 0.7);
  const TriangleMesh mesh = transformed(make_box(2 * e.x(), 2 * e.y(), 2 * e.z()), pose);
  GridOptions opt;
  opt.resolution = 24;
  opt.margin = 0.03;
  const GridBackend grid(mesh, opt);
  const Layout l = expected_layout(mesh, opt);
  expect_layout(grid, l);
  // Offset and signed distance at a point, from the box's own frame.
  const auto node_value = [&](const Vector3& x) {
    const auto [c, s] = box_closest(e, pose.inverse_transform(x));
    Eigen::Vector4d v;
    v << pose.transform(c) - x, s;
    return v;
  };
  int compared = 0;
  for (const Vector3& q : near_surface(mesh, 4000, 0.02, 35)) {
    const Vector3 g = (q - l.origin) / l.h;
    if ((g.array() < 0.0).any() || (g.array() > (l.nodes.cast<double>().array() - 1.0)).any())
      continue;
    Eigen::Vector4d blend = Eigen::Vector4d::Zero();
    for (int corner = 0; corner < 8; ++corner) {
      double w = 1.0;
      Vector3 node;
      for (int k = 0; k < 3; ++k) {
        const int i = std::min(static_cast<int>(g[k]), l.nodes[k] - 2);
        const double t = g[k] - i;
        const int bit = (corner >> k) & 1;
        w *= bit ? t : 1.0 - t;
        node[k] = l.origin[k] + l.h * (i + bit);
      }
      blend += w * node_value(node);
    }
    const double d = std::abs(blend[3]);
    const Vector3 point = q + d * blend.head<3>().normalized();
    const double exact = std::abs(node_value(q)[3]);
    if (std::abs(d - exact) < 1e-4) continue;  // (nearly) a single-face cell
    ++compared;
    const ClosestPoint c = grid.closest(q);
    EXPECT_NEAR(std::sqrt(c.squared_distance), d, 2e-6) << q.transpose();
    EXPECT_LT((c.point - point).norm(), 2e-6) << q.transpose();
  }
  EXPECT_GT(compared, 300);
}

TEST(GridBackend, GradientAgainstBoxGeometry) {
  GridOptions opt;
  opt.resolution = 24;
  opt.margin = 0.03;
  const GridBackend grid(make_box(0.24, 0.17, 0.055), opt);
  // Above and just below the top face centre region, beyond the +x face, and outside the grid.
  EXPECT_LT((grid.distance_gradient(Vector3(0.01, 0.02, 0.04)) - Vector3::UnitZ()).norm(), 1e-5);
  EXPECT_LT((grid.distance_gradient(Vector3(0.01, 0.02, 0.02)) - Vector3::UnitZ()).norm(), 1e-5);
  EXPECT_LT((grid.distance_gradient(Vector3(0.13, 0.0, 0.0)) - Vector3::UnitX()).norm(), 1e-5);
  EXPECT_LT((grid.distance_gradient(Vector3(1.0, 0.0, 0.0)) - Vector3::UnitX()).norm(), 1e-12);
  EXPECT_LT((grid.distance_gradient(Vector3(0.0, 0.0, -1.0)) + Vector3::UnitZ()).norm(), 1e-12);
  // Matches central differences of the interpolated signed distance in a single-face region.
  const Vector3 q(-0.03, 0.01, 0.037);
  Vector3 fd;
  for (int k = 0; k < 3; ++k) {
    Vector3 e = Vector3::Zero();
    e[k] = 1e-4;
    fd[k] = (grid.signed_distance(q + e) - grid.signed_distance(q - e)) / 2e-4;
  }
  EXPECT_LT((fd - grid.distance_gradient(q)).norm(), 1e-3);
}

TEST(GridBackend, ConcurrentQueriesAreIdentical) {
  GridOptions opt;
  opt.resolution = 20;
  const GridBackend grid(make_bottle(24), opt);
  const auto q = near_surface(grid.exact().mesh(), 2000, 0.08, 29);  // some outside the grid
  std::vector<ClosestPoint> serial(q.size());
  grid.closest_batch(q, serial);
  std::vector<std::vector<ClosestPoint>> out(3, std::vector<ClosestPoint>(q.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < 3; ++t) {
    threads.emplace_back([&, t] {
      for (std::size_t k = 0; k < q.size(); ++k) {
        const std::size_t i = t % 2 ? q.size() - 1 - k : k;  // different orders
        out[t][i] = grid.closest(q[i]);
      }
    });
  }
  for (auto& th : threads) th.join();
  for (const auto& o : out) {
    for (std::size_t i = 0; i < q.size(); ++i) ASSERT_EQ(o[i].point, serial[i].point);
  }
}

TEST(GridBackend, BuildIndependentOfThreadCount) {
  const auto exact = std::make_shared<const ExactBackend>(load_scaled("elephant.off", 0.2));
  for (const double band : {0.0, 0.02}) {
    GridOptions opt;
    opt.resolution = 40;
    opt.band = band;
    auto build = [&](int threads) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      return std::make_unique<GridBackend>(exact, opt);
    };
    const auto one = build(1);
    const auto two = build(2);
    EXPECT_EQ(one->band(), band);
    for (const Vector3& q : near_surface(exact->mesh(), 1000, 0.04, 28)) {
      ASSERT_EQ(one->closest(q).point, two->closest(q).point) << "band " << band;
    }
  }
}

// The narrow band build against the exact one (CGAL queries at every node) and the exact
// backend: near the surface it has the same node values (so the same answers up to float
// rounding) and the stated bound; farther away the looser bound of the coarse lattice.
TEST(GridBackend, NarrowBandAgreesWithTheExactBuild) {
  for (const std::string name : {"thesis_box", "elephant", "cow"}) {
    SCOPED_TRACE(name);
    const auto exact = std::make_shared<const ExactBackend>(
        is_preset(name) ? make_preset(name) : resolve_object(test::data_mesh(name + ".off"), 0.2));
    GridOptions dense_options;
    dense_options.cell_size = 0.003;
    dense_options.margin = 0.03;
    GridOptions band_options = dense_options;
    band_options.band = 0.01;
    band_options.coarse_factor = 3;
    const GridBackend dense(exact, dense_options), band(exact, band_options);
    const double h = 0.003, near_bound = band.distance_error_bound();
    EXPECT_EQ(near_bound, dense.distance_error_bound());
    EXPECT_NEAR(band.far_distance_error_bound(), 0.5 * std::sqrt(3.0) * 4 * h, 1e-6);
    std::vector<Vector3> queries = near_surface(exact->mesh(), 20000, 0.03, 34);
    std::mt19937_64 rng(35);
    const Eigen::AlignedBox3d box = band.bounds();
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 5000; ++i)
      queries.push_back(box.min() + box.sizes().cwiseProduct(Vector3(u(rng), u(rng), u(rng))));
    int near = 0, far = 0, near_wrong = 0, far_wrong = 0, different = 0, sign_wrong = 0;
    for (const Vector3& q : queries) {
      if (!band.in_grid(q)) continue;
      const double e = std::sqrt(exact->closest(q).squared_distance);
      const double d = std::sqrt(band.closest(q).squared_distance);
      if (e < 0.01 - std::sqrt(3.0) * h) {
        ++near;
        near_wrong += std::abs(d - e) > near_bound;
        different += std::abs(d - std::sqrt(dense.closest(q).squared_distance)) > 1e-6;
        sign_wrong += std::abs(band.signed_distance(q) - exact->signed_distance(q)) > near_bound;
      } else {
        ++far;
        far_wrong += std::abs(d - e) > band.far_distance_error_bound();
      }
    }
    EXPECT_GT(near, 8000);
    EXPECT_GT(far, 3000);
    EXPECT_EQ(near_wrong, 0);
    EXPECT_EQ(different, 0);
    EXPECT_EQ(sign_wrong, 0);
    EXPECT_EQ(far_wrong, 0);
  }
}

}  // namespace
}  // namespace vtloc::geometry
