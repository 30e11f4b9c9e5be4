// vtloc-sample-cloud end to end: the PLY it writes lies on the posed mesh within the noise, on
// faces that face the viewpoint, and the ground truth it prints is the pose that was asked for.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "tool_runner.h"
#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/geometry/point_cloud.h"

namespace vtloc::test {
namespace {

using geometry::Pose;
using geometry::Vector3;

struct Case {
  std::string object;
  Vector3 position;
  Vector3 euler;  // phi, theta, psi
  double noise;
  int seed;
};

std::string csv(const Vector3& a, const Vector3& b) {
  std::ostringstream s;
  s.precision(17);
  s << a.x() << ',' << a.y() << ',' << a.z() << ',' << b.x() << ',' << b.y() << ',' << b.z();
  return s.str();
}

class SampleCloud : public ::testing::TestWithParam<Case> {};

TEST_P(SampleCloud, PointsLieOnThePosedMeshAndGroundTruthMatches) {
  const Case& c = GetParam();
  ScratchDir dir("sample-" + c.object + "-" + std::to_string(c.seed));
  const int n = 500;
  auto r = run_tool("vtloc-sample-cloud",
                    {"--object", c.object, "--pose", csv(c.position, c.euler), "--points",
                     std::to_string(n), "--noise", std::to_string(c.noise), "--seed",
                     std::to_string(c.seed), "--json", "--out", dir.file("cloud.ply")},
                    dir.path());
  ASSERT_TRUE(r.exited_with(0)) << r.err;
  const auto j = nlohmann::json::parse(r.out);

  // Ground truth as requested, quaternion consistent with the Euler angles.
  const Pose truth = Pose::from_euler_zyx(c.position, c.euler[0], c.euler[1], c.euler[2]);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(j.at("position")[k].get<double>(), c.position[k], 1e-12);
  const auto& q = j.at("quaternion_xyzw");
  const Eigen::Quaterniond printed(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(),
                                   q[2].get<double>());
  EXPECT_NEAR(printed.norm(), 1.0, 1e-12);
  EXPECT_LT(geometry::rotation_angle_between(printed, truth.orientation), 1e-9);
  const auto& e = j.at("euler_zyx");
  const Pose from_printed_euler =
      Pose::from_euler_zyx(c.position, e[0].get<double>(), e[1].get<double>(), e[2].get<double>());
  EXPECT_LT(geometry::rotation_angle_between(from_printed_euler.orientation, truth.orientation),
            1e-9);
  EXPECT_EQ(j.at("points").get<int>(), n);

  // Every point within the noise of the posed surface (exact backend, object frame), on a face
  // turned towards the viewpoint.
  const auto cloud = geometry::read_ply_cloud(dir.file("cloud.ply"));
  ASSERT_EQ(cloud.size(), static_cast<std::size_t>(n));
  const auto mesh = geometry::make_preset(c.object);
  geometry::ExactBackend exact(mesh);
  const Vector3 viewpoint(j.at("viewpoint")[0].get<double>(), j.at("viewpoint")[1].get<double>(),
                          j.at("viewpoint")[2].get<double>());
  const Vector3 eye = truth.inverse_transform(viewpoint);
  double sum_sq = 0.0, worst = 0.0;
  int facing = 0;
  for (const auto& p_root : cloud.points) {
    const Vector3 p = truth.inverse_transform(p_root);
    std::size_t face = 0;
    const auto cp = exact.closest(p, face);
    sum_sq += cp.squared_distance;
    worst = std::max(worst, std::sqrt(cp.squared_distance));
    const auto& f = mesh.faces[face];
    const Vector3 normal = (mesh.vertices[f[1]] - mesh.vertices[f[0]])
                               .cross(mesh.vertices[f[2]] - mesh.vertices[f[0]])
                               .normalized();
    if (normal.dot(eye - cp.point) > 0.0) ++facing;
  }
  const double rms = std::sqrt(sum_sq / n);
  if (c.noise == 0.0) {
    EXPECT_LT(worst, 1e-9);
    EXPECT_EQ(facing, n);
  } else {
    // |noise| of a 3-D Gaussian exceeds 5.5 sigma with probability ~1e-6 per point.
    EXPECT_LT(worst, 5.5 * c.noise);
    // The distance to the surface is at most the noise's normal component (variance sigma^2).
    EXPECT_GT(rms, 0.75 * c.noise);
    EXPECT_LT(rms, 1.1 * c.noise);
    EXPECT_GT(facing, 0.9 * n);
  }
  EXPECT_EQ(j.at("surface_points").get<int>(), n);
}

INSTANTIATE_TEST_SUITE_P(
    Objects, SampleCloud,
    ::testing::Values(Case{"thesis_box", {-0.40, 0.0, -0.08}, {2.17, 0.0, 0.0}, 0.0, 1},
                      Case{"thesis_box", {-0.35, 0.1, -0.05}, {0.4, 0.3, -0.2}, 0.003, 2},
                      Case{"bottle", {-0.30, -0.05, 0.02}, {-1.0, 0.2, 0.1}, 0.0, 3},
                      Case{"bottle", {-0.30, -0.05, 0.02}, {1.2, -0.1, 0.0}, 0.002, 4}),
    [](const auto& info) { return info.param.object + "_" + std::to_string(info.param.seed); });

TEST(SampleCloudTool, SameSeedSameCloudDifferentSeedDifferentCloud) {
  ScratchDir dir("sample-seed");
  auto run = [&](int seed, const std::string& out) {
    return run_tool("vtloc-sample-cloud",
                    {"--object", "thesis_box", "--points", "50", "--noise", "0.002", "--seed",
                     std::to_string(seed), "--out", dir.file(out)},
                    dir.path());
  };
  ASSERT_TRUE(run(7, "a.ply").exited_with(0));
  ASSERT_TRUE(run(7, "b.ply").exited_with(0));
  ASSERT_TRUE(run(8, "c.ply").exited_with(0));
  EXPECT_EQ(slurp(dir.file("a.ply")), slurp(dir.file("b.ply")));
  EXPECT_NE(slurp(dir.file("a.ply")), slurp(dir.file("c.ply")));
}

}  // namespace
}  // namespace vtloc::test
