// Exact backend and ray caster against brute force over all triangles.
#include "vtloc/geometry/exact_backend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <thread>

#include "brute_force.h"
#include "test_util.h"
#include "vtloc/geometry/mesh_io.h"
#include "vtloc/geometry/mesh_ops.h"
#include "vtloc/geometry/primitives.h"
#include "vtloc/geometry/ray_caster.h"

namespace vtloc::geometry {
namespace {

TriangleMesh elephant() {
  MeshLoadOptions o;
  o.largest_dimension = 0.2;
  o.recenter = true;
  return load_mesh(test::data_mesh("elephant.off"), o);
}

std::vector<Vector3> random_queries(const TriangleMesh& m, int n, double grow, unsigned seed) {
  const Eigen::AlignedBox3d b = bounding_box(m);
  std::mt19937_64 rng(seed);
  std::vector<Vector3> q;
  for (int i = 0; i < n; ++i) {
    Vector3 u;
    for (int k = 0; k < 3; ++k) {
      u[k] = std::uniform_real_distribution<double>(b.min()[k] - grow, b.max()[k] + grow)(rng);
    }
    q.push_back(u);
  }
  return q;
}

TEST(ExactBackend, MatchesBruteForce) {
  // Fewer queries on the larger mesh keep the brute force fast under sanitizers.
  for (const auto& [m, n] : {std::pair{make_box(0.24, 0.17, 0.055), 300},
                             std::pair{make_bottle(24), 300}, std::pair{elephant(), 100}}) {
    const auto backend = make_exact_backend(m);
    EXPECT_EQ(backend->name(), "exact");
    for (const Vector3& q : random_queries(m, n, 0.05, 11)) {
      const auto [p, d2] = test::brute_closest(m, q);
      const ClosestPoint c = backend->closest(q);
      EXPECT_NEAR(c.squared_distance, d2, 1e-12);
      EXPECT_NEAR(c.squared_distance, (c.point - q).squaredNorm(), 1e-15);
      EXPECT_NEAR(backend->squared_distance(q), d2, 1e-12);
      // The closest point itself is unique almost surely for random queries.
      EXPECT_LT((c.point - p).norm(), 1e-7);
    }
  }
}

TEST(ExactBackend, BatchMatchesSingle) {
  const TriangleMesh m = make_bottle(24);
  const auto backend = make_exact_backend(m);
  const auto q = random_queries(m, 100, 0.02, 12);
  std::vector<ClosestPoint> out(q.size());
  backend->closest_batch(q, out);
  for (std::size_t i = 0; i < q.size(); ++i) {
    EXPECT_EQ(out[i].point, backend->closest(q[i]).point);
  }
}

TEST(ExactBackend, HintedQueriesGiveTheSameDistance) {
  const TriangleMesh m = elephant();
  const ExactBackend backend(m);
  const auto q = random_queries(m, 200, 0.05, 17);
  std::mt19937_64 rng(18);
  std::uniform_int_distribution<std::size_t> any_face(0, m.faces.size() - 1);
  for (const Vector3& x : q) {
    // Any surface point works as a hint (a face vertex here), near or far from the answer.
    const std::size_t hf = any_face(rng);
    const Vector3 hp = m.vertices[m.faces[hf][0]];
    std::size_t face = 0;
    const ClosestPoint h = backend.closest_from_hint(x, hp, hf, face);
    EXPECT_NEAR(h.squared_distance, backend.closest(x).squared_distance, 1e-15);
    const Vector3 n = face_normal(m, face);
    EXPECT_LT(std::abs((h.point - m.vertices[m.faces[face][0]]).dot(n)), 1e-12);  // on its plane
  }
  EXPECT_THROW(
      {
        std::size_t f = 0;
        backend.closest_from_hint(Vector3::Zero(), Vector3::Zero(), m.faces.size(), f);
      },
      std::out_of_range);
}

TEST(ExactBackend, SignedDistanceBoxAnalytic) {
  const Vector3 half(0.12, 0.085, 0.0275);
  const ExactBackend backend(make_box(0.24, 0.17, 0.055));
  ASSERT_TRUE(backend.is_closed());
  for (const Vector3& q : random_queries(backend.mesh(), 2000, 0.03, 13)) {
    // Analytic signed distance of an axis-aligned box.
    const Vector3 d = q.cwiseAbs() - half;
    const double outside = d.cwiseMax(0.0).norm();
    const double inside = std::min(d.maxCoeff(), 0.0);
    EXPECT_NEAR(backend.signed_distance(q), outside + inside, 1e-12) << q.transpose();
  }
}

TEST(ExactBackend, SignedDistanceElephantMatchesRayParity) {
  const ExactBackend backend(elephant());
  ASSERT_TRUE(backend.is_closed());
  for (const Vector3& q : random_queries(backend.mesh(), 120, 0.01, 14)) {
    const double s = backend.signed_distance(q);
    EXPECT_NEAR(std::abs(s), std::sqrt(backend.squared_distance(q)), 1e-15);
    EXPECT_EQ(s < 0.0, test::brute_inside(backend.mesh(), q)) << q.transpose() << " s=" << s;
  }
}

TEST(ExactBackend, OpenMeshHasNoSign) {
  TriangleMesh open = make_box(1, 1, 1);
  open.faces.pop_back();
  const ExactBackend backend(open);
  EXPECT_FALSE(backend.is_closed());
  EXPECT_THROW(backend.signed_distance(Vector3::Zero()), std::logic_error);
}

TEST(ExactBackend, RejectsInvalidMesh) {
  TriangleMesh bad = make_box(1, 1, 1);
  bad.faces[3][1] = 99;
  EXPECT_THROW(ExactBackend{bad}, std::invalid_argument);
  EXPECT_THROW(ExactBackend{TriangleMesh{}}, std::invalid_argument);
}

TEST(ExactBackend, ConcurrentQueriesAreIdentical) {
  const TriangleMesh m = elephant();
  const auto backend = make_exact_backend(m);
  const auto q = random_queries(m, 1000, 0.05, 15);
  std::vector<ClosestPoint> serial(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) serial[i] = backend->closest(q[i]);
  constexpr int kThreads = 4;
  std::vector<std::vector<ClosestPoint>> results(kThreads, std::vector<ClosestPoint>(q.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      // Each thread walks the queries in its own order to interleave differently.
      std::vector<std::size_t> order(q.size());
      std::iota(order.begin(), order.end(), 0);
      std::shuffle(order.begin(), order.end(), std::mt19937_64(100 + t));
      for (std::size_t i : order) results[t][i] = backend->closest(q[i]);
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) {
    for (std::size_t i = 0; i < q.size(); ++i) {
      ASSERT_EQ(results[t][i].point, serial[i].point);
      ASSERT_EQ(results[t][i].squared_distance, serial[i].squared_distance);
    }
  }
}

TEST(RayCaster, FirstHitMatchesBruteForce) {
  const TriangleMesh m = elephant();
  const ExactBackend backend(m);
  const RayCaster caster(backend);
  std::mt19937_64 rng(16);
  std::normal_distribution<double> n(0.0, 1.0);
  int hits = 0;
  for (int i = 0; i < 150; ++i) {
    const Vector3 origin = 0.3 * Vector3(n(rng), n(rng), n(rng)).normalized();
    const Vector3 target = 0.03 * Vector3(n(rng), n(rng), n(rng));
    const Vector3 dir = target - origin;  // not normalised on purpose
    const auto expected = test::brute_first_hit(m, origin, dir.normalized());
    const auto hit = caster.first_hit(origin, dir);
    ASSERT_EQ(hit.has_value(), expected.has_value());
    if (!hit) continue;
    ++hits;
    EXPECT_NEAR(hit->distance, *expected, 1e-9);
    EXPECT_LT((hit->point - (origin + *expected * dir.normalized())).norm(), 1e-9);
    EXPECT_LT(face_normal(m, hit->face).dot(dir), 0.0);  // first hit from outside: a front face
    EXPECT_TRUE(caster.segment_blocked(origin, target + dir));
  }
  EXPECT_GT(hits, 50);
  EXPECT_FALSE(caster.first_hit(Vector3(1, 1, 1), Vector3(1, 0, 0)).has_value());
  EXPECT_FALSE(caster.segment_blocked(Vector3(1, 1, 1), Vector3(2, 1, 1)));
  EXPECT_THROW(caster.first_hit(Vector3::Zero(), Vector3::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace vtloc::geometry
