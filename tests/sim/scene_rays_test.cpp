// The image ray caster (culled by image tiles) against MuJoCo's own mj_ray, ray by ray: the
// same geom and the same distance, bit for bit, at every pixel and at sub-pixel samples, for
// camera poses that see the object, the hand, the table's edge and the floor, and one inside
// the table's bounding sphere.
#include "scene_rays.h"

#include <gtest/gtest.h>

#include "vtloc/sim/depth_camera.h"
#include "world_impl.h"

namespace vtloc::sim {
namespace {

struct Count {
  int rays = 0, hits = 0, object = 0, hand = 0, mismatches = 0;
};

Count compare_with_mj_ray(const World& world, const CameraIntrinsics& k, const Pose& camera,
                          double offset) {
  const World::Impl& w = world.impl();
  const Eigen::Vector3d eye = w.to_world(camera.position);
  const detail::SceneRays rays(w.model, w.data, w.ray_groups, k, eye,
                               w.root_in_world.orientation * camera.orientation);
  Count count;
  const mjtNum pnt[3] = {eye.x(), eye.y(), eye.z()};
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const detail::RayHit hit = rays.cast(u + offset, v - offset);
      const mjtNum vec[3] = {hit.direction.x(), hit.direction.y(), hit.direction.z()};
      int geom = -1;
      const double distance = mj_ray(w.model, w.data, pnt, vec, w.ray_groups.data(), 1, -1, &geom);
      ++count.rays;
      count.hits += geom >= 0;
      count.object += geom == w.object_geom;
      count.hand += geom >= 0 && geom == w.tip_geom[0];
      if (geom != hit.geom || distance != hit.distance) ++count.mismatches;
    }
  }
  return count;
}

Scenario scene_with_hand_in_view() {
  Scenario s = thesis_scenario(box_mesh(0.24, 0.17, 0.055));
  // The hand between the default camera and the box.
  const Vector3 eye = DepthCameraConfig{}.pose.position;
  s.hand.initial.wrist =
      eye + 0.6 * (Vector3(-0.40, 0.0, -0.0725) - eye) - s.hand.geometry.palm_centre;
  return s;
}

TEST(SceneRays, EqualMjRayAtEveryPixelAndSubPixelSample) {
  World world(scene_with_hand_in_view());
  world.step(5);
  const CameraIntrinsics k = CameraIntrinsics::from_fov(200, 150, 1.0);
  for (const double offset : {0.0, 0.37, -0.5}) {
    const Count c = compare_with_mj_ray(world, k, DepthCameraConfig{}.pose, offset);
    EXPECT_EQ(c.mismatches, 0) << "offset " << offset;
    EXPECT_GT(c.object, 500);  // the comparison covers object pixels...
    EXPECT_GT(c.hits, c.rays / 2);
  }
}

TEST(SceneRays, EqualMjRayFromOtherViewpoints) {
  World world(scene_with_hand_in_view());
  const CameraIntrinsics k = CameraIntrinsics::from_fov(160, 120, 1.4);
  const Pose views[] = {
      look_at({-0.40, 0.30, 0.10}, {-0.40, 0.0, -0.07}),    // from the side, the table's edge
      look_at({-0.10, -0.01, -0.03}, {-0.40, 0.0, -0.07}),  // low, just above the table
      look_at({0.6, 1.2, 0.8}, {-0.40, 0.0, -0.07}),        // far: the floor plane around
      look_at({-0.40, 0.05, -0.05}, {-0.40, 0.0, -0.2}),    // inside the table's bound, steep
  };
  int fingertip_rays = 0;
  for (const Pose& view : views) {
    const Count c = compare_with_mj_ray(world, k, view, 0.2);
    EXPECT_EQ(c.mismatches, 0) << "view at " << view.position.transpose();
    fingertip_rays += c.hand;
  }
  EXPECT_GT(fingertip_rays, 0);  // ...and the hand's
}

TEST(SceneRays, SeesTheGeomsMjRaySees) {
  World world(thesis_scenario(box_mesh(0.24, 0.17, 0.055)));
  const World::Impl& w = world.impl();
  int seen = 0;
  for (int g = 0; g < w.model->ngeom; ++g) {
    const bool sees = detail::ray_sees_geom(w.model, g, w.ray_groups);
    seen += sees;
    // Collision pieces of the object are invisible to cameras (their group is off).
    if (w.is_object_collision_geom(g) && g != w.object_geom) {
      EXPECT_FALSE(sees) << g;
    }
  }
  EXPECT_GT(seen, 3);
  EXPECT_TRUE(detail::ray_sees_geom(w.model, w.object_geom, w.ray_groups));
}

}  // namespace
}  // namespace vtloc::sim
