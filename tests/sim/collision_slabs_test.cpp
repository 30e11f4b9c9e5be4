// Layered collision geometry: the convex slabs of a solid of revolution follow its profile
// (checked against the bottle's analytic profile), a box stays one hull, and a world built with
// the slabs still rests the object on the table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "mjcf_builder.h"
#include "vtloc/geometry/primitives.h"
#include "vtloc/sim/scenario.h"
#include "vtloc/sim/world.h"

namespace vtloc::sim {
namespace {

// The bottle's profile in its recentred frame: heights from the bottom minus half the height.
std::vector<double> profile_heights() {
  const auto profile = geometry::bottle_profile();
  const double h = profile.back().z;
  std::vector<double> z;
  for (const auto& p : profile) z.push_back(p.z - h / 2);
  z.erase(
      std::unique(z.begin(), z.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }),
      z.end());
  return z;
}

TEST(CollisionSlabs, BottleSlabsFollowTheProfile) {
  const geometry::TriangleMesh bottle = geometry::make_bottle();
  const auto slabs = detail::convex_slabs(bottle);
  const std::vector<double> heights = profile_heights();
  ASSERT_EQ(heights.size(), 10u);  // 11 profile points, the cap's lip is a step at one height
  ASSERT_EQ(slabs.size(), heights.size() - 1);
  for (std::size_t k = 0; k < slabs.size(); ++k) {
    std::set<long> levels;
    for (std::size_t i : slabs[k]) {
      const double z = bottle.vertices[i].z();
      EXPECT_TRUE(std::abs(z - heights[k]) < 1e-6 || std::abs(z - heights[k + 1]) < 1e-6)
          << "slab " << k << " vertex z " << z;
      levels.insert(std::lround(z * 1e6));
    }
    EXPECT_EQ(levels.size(), 2u) << "slab " << k;
  }
  // The neck (relative radius 0.36 from 0.82 h to 0.90 h): only neck vertices, none of the
  // cap's lip (0.42) that the hull of the whole mesh would reach over the neck.
  const auto profile = geometry::bottle_profile();
  const double h = profile.back().z;
  std::size_t neck = slabs.size();
  for (std::size_t k = 0; k < heights.size() - 1; ++k) {
    if (std::abs(heights[k] - (0.82 * h - h / 2)) < 1e-9) neck = k;
  }
  ASSERT_LT(neck, slabs.size());
  for (std::size_t i : slabs[neck]) {
    const auto& v = bottle.vertices[i];
    const double r = std::hypot(v.x() / 0.042, v.y() / 0.0475);
    EXPECT_NEAR(r, 0.36, 1e-6);
  }
}

TEST(CollisionSlabs, BoxAndUnlayeredMeshesKeepTheHull) {
  EXPECT_TRUE(detail::convex_slabs(box_mesh(0.2, 0.1, 0.05)).empty());
  // An icosphere-like mesh with faces spanning several heights is not layered.
  geometry::TriangleMesh tetra;
  tetra.vertices = {{0, 0, 0}, {1, 0, 0.5}, {0, 1, 0.7}, {0, 0, 1}};
  tetra.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  EXPECT_TRUE(detail::convex_slabs(tetra).empty());
}

TEST(CollisionSlabs, LayeredBottleRestsOnTheTable) {
  Scenario s = thesis_scenario(geometry::make_bottle(), 0.5);
  s.object.layered_collision = true;
  World world(s);
  EXPECT_NE(world.mjcf().find(std::string(detail::kObjectPiece) + "0"), std::string::npos);
  world.run_until(0.3);
  const Pose settled = world.object_pose();
  // Table top at root z -0.10; the recentred bottle's bottom is half its height below its centre.
  const double h = geometry::bottle_profile().back().z;
  EXPECT_NEAR(settled.position.z(), -0.10 + h / 2, 1.5e-3);
  world.run_until(1.3);
  EXPECT_LT((world.object_pose().position - settled.position).norm(), 1e-3);
}

}  // namespace
}  // namespace vtloc::sim
