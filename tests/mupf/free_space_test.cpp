// The free-space term on open meshes (rays from the probes to the camera) and closed ones
// (signed distance), against the analytic geometry of an axis-aligned box.
#include "vtloc/mupf/free_space.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "vtloc/geometry/mesh_ops.h"
#include "vtloc/geometry/primitives.h"

using namespace vtloc;
using geometry::Vector3;

namespace {

// The cube [-0.1, 0.1]^3 without its top (+z) face.
geometry::TriangleMesh open_cube() {
  geometry::TriangleMesh m = geometry::make_box(0.2, 0.2, 0.2);
  std::erase_if(m.faces, [&](const auto& f) {
    for (const auto i : f)
      if (m.vertices[i].z() < 0.099) return false;
    return true;
  });
  return m;
}

// Blocked probes: depth = min(distance to the first crossing, distance to the surface).
TEST(FreeSpace, OpenMeshDepthFromTheFirstCrossing) {
  const geometry::TriangleMesh m = open_cube();
  ASSERT_EQ(m.faces.size(), 10u);
  const auto exact = std::make_shared<const geometry::ExactBackend>(m);
  ASSERT_FALSE(exact->is_closed());
  const mupf::FreeSpace fs = mupf::make_free_space(exact, nullptr, Vector3(1, 0, 0));
  ASSERT_TRUE(fs.rays);
  ASSERT_FALSE(fs.signed_distance);
  // From the centre: through the opening is free, through a wall 0.1 m away is not; from off
  // centre, the wall crossed 0.13 m away is farther than the bottom (0.06 m).
  EXPECT_EQ(mupf::free_space_depth(fs, Vector3(0, 0, 0), Vector3(0, 0, 1)), 0.0);
  EXPECT_NEAR(mupf::free_space_depth(fs, Vector3(0, 0, 0), Vector3(1, 0, 0)), 0.1, 1e-12);
  EXPECT_NEAR(mupf::free_space_depth(fs, Vector3(0.02, 0.03, -0.04), Vector3(0.02, -1, -0.04)),
              0.06, 1e-12);
  // Outside: free towards the camera, blocked by the cube behind it (occlusion), and free when
  // the cube lies beyond the camera.
  EXPECT_EQ(mupf::free_space_depth(fs, Vector3(0.15, 0, 0), Vector3(1, 0, 0)), 0.0);
  EXPECT_NEAR(mupf::free_space_depth(fs, Vector3(-0.15, 0, 0), Vector3(1, 0, 0)), 0.05, 1e-12);
  EXPECT_EQ(mupf::free_space_depth(fs, Vector3(-0.15, 0, 0), Vector3(-0.12, 0, 0)), 0.0);
}

TEST(FreeSpace, ClosedMeshDepthIsMinusTheSignedDistance) {
  const auto exact =
      std::make_shared<const geometry::ExactBackend>(geometry::make_box(0.2, 0.2, 0.2));
  const mupf::FreeSpace fs = mupf::make_free_space(exact, nullptr, Vector3(1, 0, 0));
  ASSERT_TRUE(fs.signed_distance);
  const Vector3 camera(0, 0, 1);  // not used by the signed rule: the probe's depth alone
  EXPECT_NEAR(mupf::free_space_depth(fs, Vector3(0.07, 0.01, 0), camera), 0.03, 1e-12);
  EXPECT_EQ(mupf::free_space_depth(fs, Vector3(0.13, 0.01, 0), camera), 0.0);
  EXPECT_THROW(mupf::make_free_space(nullptr, nullptr, camera), std::invalid_argument);
}

// The open cube seen from +x, the cloud on its +x wall: at the true pose every probe is free;
// moved 0.2 m towards the camera the cube fits the cloud with its far (-x) wall, and each
// probe's way to the camera crosses the +x wall 0.18 m away: the capped penalty
// ½ (3σ/σ)² = 4.5 per point.
TEST(FreeSpace, OpenMeshPenalisesTheFarSideFitOnly) {
  const geometry::TriangleMesh m = open_cube();
  const auto exact = std::make_shared<const geometry::ExactBackend>(m);
  const Vector3 camera(1.0, 0.0, 0.0);
  std::vector<Vector3> cloud;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) cloud.emplace_back(0.1, -0.08 + 0.04 * i, -0.08 + 0.04 * j);
  mupf::ProximityNoise noise;
  noise.sigma = 0.005;
  const mupf::ProximityModel plain(exact, cloud, noise);
  const mupf::ProximityModel with(exact, cloud, noise,
                                  mupf::make_free_space(exact, nullptr, camera));
  const geometry::Pose truth;
  geometry::Pose far_side;
  far_side.position = Vector3(0.2, 0.0, 0.0);
  EXPECT_NEAR(plain.log_likelihood_at(far_side), plain.log_likelihood_at(truth), 1e-9);
  EXPECT_EQ(with.log_likelihood_at(truth), plain.log_likelihood_at(truth));
  EXPECT_NEAR(with.log_likelihood_at(far_side), plain.log_likelihood_at(far_side) - 4.5 * 25, 1e-6);
}

}  // namespace
