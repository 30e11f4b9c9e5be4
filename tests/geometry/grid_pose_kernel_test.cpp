// GridBackend::closest_from_poses (the filter's fused kernel) against closest(): the same closest
// points up to float rounding inside the grid, exactly the exact backend's outside it, every
// output layout (strides, points only, squared distances only), and values independent of the
// batch (pose count, point count, position in a block of four).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "test_util.h"
#include "vtloc/geometry/grid_backend.h"
#include "vtloc/geometry/mesh_io.h"
#include "vtloc/geometry/primitives.h"
#include "vtloc/geometry/simd.h"

namespace vtloc::geometry {
namespace {

std::vector<Pose> random_poses(int k, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Pose> poses;
  for (int j = 0; j < k; ++j) {
    Pose p;
    p.position = Vector3(g(rng), g(rng), g(rng)) * 0.1;
    p.orientation = exp_so3(Vector3(g(rng), g(rng), g(rng)));
    poses.push_back(p);
  }
  return poses;
}

// Root-frame points whose object-frame queries (at poses[0]) lie near the surface of `mesh`,
// some far outside the grid, one non-finite.
std::vector<Vector3> root_points(const TriangleMesh& mesh, const Pose& pose, int m,
                                 std::mt19937_64& rng) {
  std::uniform_int_distribution<std::size_t> vertex(0, mesh.vertices.size() - 1);
  std::normal_distribution<double> g(0.0, 0.01);
  std::vector<Vector3> pts;
  for (int i = 0; i < m; ++i) {
    Vector3 q = mesh.vertices[vertex(rng)] + Vector3(g(rng), g(rng), g(rng));
    if (i % 11 == 5) q *= 4.0;  // outside the grid
    pts.push_back(pose.transform(q));
  }
  if (m >= 3) pts[m / 2] = Vector3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  return pts;
}

void check_against_closest(const GridBackend& grid, const TriangleMesh& mesh, int m, int k,
                           unsigned seed) {
  std::mt19937_64 rng(seed);
  const std::vector<Pose> poses = random_poses(k, rng);
  // Poses near poses[0] as in the filter's sigma points, and one unrelated pose.
  std::vector<Pose> all = {poses[0]};
  for (int j = 1; j < k; ++j)
    all.push_back(j == k - 1
                      ? poses[j]
                      : poses[0].oplus(
                            (Vector6() << 0.002 * j, 0, -0.001 * j, 0.01, 0, 0.02 * j).finished()));
  const std::vector<Vector3> pts = root_points(mesh, all[0], m, rng);
  const std::size_t ld = 3 * m + 5, sq_ld = m + 3;  // padded columns
  std::vector<double> h(ld * k, -7.0), sq(sq_ld * k, -7.0);
  grid.closest_from_poses(all, pts, h.data(), ld, sq.data(), sq_ld);
  int inside = 0, outside = 0;
  for (int j = 0; j < k; ++j) {
    for (int i = 0; i < m; ++i) {
      const Vector3 q = all[j].rotation().transpose() * (pts[i] - all[j].position);
      const Vector3 got(h[j * ld + 3 * i], h[j * ld + 3 * i + 1], h[j * ld + 3 * i + 2]);
      const double got_sq = sq[j * sq_ld + i];
      if (!q.allFinite()) {  // the exact backend's answer, NaN or not, but the same
        const ClosestPoint c = grid.exact().closest(q);
        const Vector3 want = all[j].rotation() * c.point + all[j].position;
        EXPECT_EQ(got.hasNaN(), want.hasNaN());
        continue;
      }
      if (grid.in_grid(q)) {
        ++inside;
        const ClosestPoint c = grid.closest(q);
        const Vector3 want = all[j].rotation() * c.point + all[j].position;
        EXPECT_LT((got - want).norm(), 1e-6) << "pose " << j << " point " << i;
        EXPECT_NEAR(got_sq, c.squared_distance, 1e-6 * std::sqrt(c.squared_distance) + 1e-12);
      } else {
        ++outside;
        const ClosestPoint c = grid.exact().closest(q);
        const Vector3 want = all[j].rotation() * c.point + all[j].position;
        EXPECT_EQ(got, want) << "pose " << j << " point " << i;
        EXPECT_EQ(got_sq, c.squared_distance);
      }
    }
    for (std::size_t r = 3 * m; r < ld; ++r) EXPECT_EQ(h[j * ld + r], -7.0);  // padding untouched
    for (std::size_t r = m; r < sq_ld; ++r) EXPECT_EQ(sq[j * sq_ld + r], -7.0);
  }
  EXPECT_GT(inside, m * k / 2);
  if (m >= 6) {
    EXPECT_GT(outside, 0);
  }
}

TEST(GridPoseKernel, MatchesClosestOnBoxAndMesh) {
  const TriangleMesh box = make_box(0.24, 0.17, 0.055);
  GridOptions o;
  o.cell_size = 0.004;
  o.margin = 0.05;
  const GridBackend grid_box(box, o);
  for (int m : {1, 3, 4, 5, 33, 70}) check_against_closest(grid_box, box, m, 13, 100 + m);
  check_against_closest(grid_box, box, 40, 1, 7);

  MeshLoadOptions lo;
  lo.largest_dimension = 0.2;
  lo.recenter = true;
  const TriangleMesh elephant = load_mesh(test::data_mesh("elephant.off"), lo);
  const GridBackend grid_elephant(elephant, o);
  check_against_closest(grid_elephant, elephant, 70, 13, 3);
}

TEST(GridPoseKernel, ValuesIndependentOfTheBatch) {
  const TriangleMesh box = make_box(0.24, 0.17, 0.055);
  GridOptions o;
  o.cell_size = 0.005;
  o.margin = 0.04;
  const GridBackend grid(box, o);
  std::mt19937_64 rng(9);
  const std::vector<Pose> poses = random_poses(13, rng);
  const std::vector<Vector3> pts = root_points(box, poses[0], 45, rng);
  const std::size_t m = pts.size();
  std::vector<double> all(3 * m * 13), all_sq(m * 13);
  grid.closest_from_poses(poses, pts, all.data(), 3 * m, all_sq.data(), m);
  // One pose at a time, one point at a time (other lanes and blocks), points or squares only.
  for (std::size_t j = 0; j < poses.size(); ++j) {
    std::vector<double> one(3 * m), one_sq(m);
    grid.closest_from_poses({&poses[j], 1}, pts, one.data(), 3 * m, nullptr, 0);
    grid.closest_from_poses({&poses[j], 1}, pts, nullptr, 0, one_sq.data(), m);
    for (std::size_t i = 0; i < m; ++i) {
      double single[3], single_sq;
      grid.closest_from_poses({&poses[j], 1}, {&pts[i], 1}, single, 3, &single_sq, 1);
      for (int c = 0; c < 3; ++c) {
        const double a = all[j * 3 * m + 3 * i + c];
        if (std::isnan(a)) {
          EXPECT_TRUE(std::isnan(one[3 * i + c]) && std::isnan(single[c]));
          continue;
        }
        EXPECT_EQ(a, one[3 * i + c]);
        EXPECT_EQ(a, single[c]);
      }
      if (!std::isnan(all_sq[j * m + i])) {
        EXPECT_EQ(all_sq[j * m + i], one_sq[i]);
        EXPECT_EQ(all_sq[j * m + i], single_sq);
      }
    }
  }
  grid.closest_from_poses(poses, {}, nullptr, 0, nullptr, 0);  // nothing to do, no crash
  grid.closest_from_poses({}, pts, nullptr, 0, nullptr, 0);
}

// Every SIMD level must give the portable (plain C++) variant's bits for every output, inside
// the grid, outside it and for non-finite points, on a box and a curved mesh, for several batch
// shapes.
TEST(GridPoseKernel, EverySimdLevelGivesThePortableBits) {
  std::vector<SimdLevel> levels;
  for (SimdLevel l : {SimdLevel::sse2, SimdLevel::avx2})
    if (simd_level_available(l)) levels.push_back(l);
  ASSERT_FALSE(levels.empty()) << "no SIMD level to compare on this machine";
  const SimdLevel before = simd_level();
  MeshLoadOptions lo;
  lo.largest_dimension = 0.2;
  lo.recenter = true;
  GridOptions o;
  o.cell_size = 0.004;
  o.margin = 0.05;
  const TriangleMesh meshes[] = {make_box(0.24, 0.17, 0.055),
                                 load_mesh(test::data_mesh("elephant.off"), lo)};
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  for (const TriangleMesh& mesh : meshes) {
    const GridBackend grid(mesh, o);
    for (int m : {1, 4, 7, 33, 500}) {
      std::mt19937_64 rng(50 + m);
      std::vector<Pose> poses = random_poses(13, rng);
      for (int j = 1; j < 12; ++j)  // sigma-point-like neighbours of poses[0]
        poses[j] = poses[0].oplus(
            (Vector6() << 0.003 * j, -0.002, 0.001 * j, 0.02, -0.01 * j, 0.0).finished());
      const std::vector<Vector3> pts = root_points(mesh, poses[0], m, rng);
      const std::size_t ld = 3 * m, sq_ld = m;
      std::vector<double> h_ref(ld * 13), sq_ref(sq_ld * 13);
      set_simd_level(SimdLevel::portable);
      grid.closest_from_poses(poses, pts, h_ref.data(), ld, sq_ref.data(), sq_ld);
      for (SimdLevel level : levels) {
        std::vector<double> h(ld * 13), sq(sq_ld * 13);
        set_simd_level(level);
        grid.closest_from_poses(poses, pts, h.data(), ld, sq.data(), sq_ld);
        int differing = 0;
        for (std::size_t r = 0; r < h.size(); ++r) differing += bits(h[r]) != bits(h_ref[r]);
        for (std::size_t r = 0; r < sq.size(); ++r) differing += bits(sq[r]) != bits(sq_ref[r]);
        EXPECT_EQ(differing, 0) << simd_level_name(level) << ", " << mesh.faces.size()
                                << " faces, m = " << m;
      }
    }
  }
  set_simd_level(before);
}

}  // namespace
}  // namespace vtloc::geometry
