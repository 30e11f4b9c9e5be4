// The colour camera against geometry computed here: the registered depth of the table top is
// the ray / plane intersection, the object's textured top face shows the texture's grey under
// the documented lighting, rays that meet nothing show the background, supersampling averages
// across a texture edge, and the image does not depend on the threads or on anything but the
// seed.
#include "vtloc/sim/colour_camera.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

namespace vtloc::sim {
namespace {

const Vector3 kBox{0.24, 0.17, 0.055};

Scenario box_scenario() { return thesis_scenario(box_mesh(kBox.x(), kBox.y(), kBox.z())); }

Vector3 ray_in_root(const ColourCameraConfig& c, double u, double v) {
  const CameraIntrinsics& k = c.intrinsics;
  return c.pose.orientation * Vector3((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
}

// Where a ray meets the plane of the object's top face, in the object frame.
Vector3 top_face_point(const ColourCameraConfig& c, const Pose& object, const Vector3& ray) {
  const Vector3 up = object.orientation * Vector3::UnitZ();
  const Vector3 top_point = object.transform(Vector3(0, 0, kBox.z() / 2));
  const double t = up.dot(top_point - c.pose.position) / up.dot(ray);
  return object.inverse_transform(c.pose.position + t * ray);
}

// Black where the object's x > 0, white elsewhere: a sharp vertical edge across the top face.
std::optional<double> half_black(const Vector3& p) { return p.x() > 0 ? 0.0 : 1.0; }

TEST(ColourCamera, DepthOfTheTableTopIsTheRayPlaneIntersection) {
  const Scenario s = box_scenario();
  World world(s);
  ColourCameraConfig c;
  c.intrinsics = CameraIntrinsics::from_fov(160, 120, 1.0);
  c.pose = look_at({-0.15, 0.25, 0.15}, {-0.25, 0.25, -0.1});  // the table beside the object
  const RgbdImage image = ColourCamera(c, 1).capture(world);
  const double top = s.root_in_world.inverse_transform(s.table.top_centre_world).z();
  const Pose object = world.object_pose();
  int checked = 0;
  for (int v = 0; v < c.intrinsics.height; ++v) {
    for (int u = 0; u < c.intrinsics.width; ++u) {
      const Vector3 ray = ray_in_root(c, u, v);  // z = 1 in the optical frame
      const double t = (top - c.pose.position.z()) / ray.z();
      if (t <= 0) continue;
      const Vector3 hit = c.pose.position + t * ray;
      // Far from the object and from the table's edges (the table is 1 x 1 m here or larger).
      if ((hit - object.position).head<2>().norm() < 0.25) continue;
      if ((hit - s.root_in_world.inverse_transform(s.table.top_centre_world)).head<2>().norm() >
          0.3)
        continue;
      ASSERT_NEAR(image.depth[static_cast<std::size_t>(v * c.intrinsics.width + u)], t, 1e-5)
          << u << "," << v;
      ++checked;
    }
  }
  EXPECT_GT(checked, 800);
}

TEST(ColourCamera, TexturedTopFaceShowsTheTextureUnderTheLighting) {
  World world(box_scenario());
  ColourCameraConfig c;
  c.intrinsics = CameraIntrinsics::from_fov(320, 240, 0.9);
  ColourCamera camera(c, 1);
  camera.set_object_texture(half_black);
  const RgbdImage image = camera.capture(world);
  const Pose object = world.object_pose();
  const Vector3 up = object.orientation * Vector3::UnitZ();  // the top face's normal
  int white = 0, black = 0;
  for (int v = 0; v < c.intrinsics.height; ++v) {
    for (int u = 0; u < c.intrinsics.width; ++u) {
      const Vector3 ray = ray_in_root(c, u, v);
      const Vector3 local = top_face_point(c, object, ray);
      // Inside the top face, away from its edges and from the texture's edge at x = 0.
      if (std::abs(local.x()) > kBox.x() / 2 - 0.005 ||
          std::abs(local.y()) > kBox.y() / 2 - 0.005 || std::abs(local.x()) < 0.005)
        continue;
      const Vector3 d = ray.normalized();
      const double light = c.ambient + (1 - c.ambient) * (0.6 * -up.dot(d) + 0.4 * up.z());
      const double expected = (local.x() > 0 ? 0.0 : 255.0) * light;
      const std::size_t at = 3 * static_cast<std::size_t>(v * c.intrinsics.width + u);
      for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(image.rgb[at + ch], expected, 0.51);
      (local.x() > 0 ? black : white)++;
    }
  }
  EXPECT_GT(white, 500);
  EXPECT_GT(black, 500);
}

TEST(ColourCamera, NothingInViewIsTheBackground) {
  World world(box_scenario());
  ColourCameraConfig c;
  c.intrinsics = CameraIntrinsics::from_fov(40, 30, 0.5);
  c.pose = look_at({0, 0, 0.3}, {1.0, 0.0, 5.0});  // up into the sky
  const RgbdImage image = ColourCamera(c, 1).capture(world);
  for (std::size_t i = 0; i < image.depth.size(); ++i) {
    ASSERT_EQ(image.depth[i], 0.0f);
    for (int ch = 0; ch < 3; ++ch) ASSERT_EQ(image.rgb[3 * i + ch], c.background[ch]);
  }
}

TEST(ColourCamera, SupersamplingAveragesAcrossAnEdge) {
  World world(box_scenario());
  const Pose object = world.object_pose();
  std::array<int, 2> mixed{}, band{};
  for (const int s : {1, 3}) {
    ColourCameraConfig c;
    c.supersample = s;
    ColourCamera camera(c, 1);
    camera.set_object_texture(half_black);
    const RgbdImage image = camera.capture(world);
    // Pixels whose centre sees the top face within 2 mm of the texture's edge (x = 0).
    for (int v = 0; v < c.intrinsics.height; ++v) {
      for (int u = 0; u < c.intrinsics.width; ++u) {
        const Vector3 local = top_face_point(c, object, ray_in_root(c, u, v));
        if (std::abs(local.x()) > 0.002 || std::abs(local.y()) > kBox.y() / 2 - 0.005) continue;
        const int g = image.rgb[3 * static_cast<std::size_t>(v * c.intrinsics.width + u)];
        ++band[s == 1 ? 0 : 1];
        if (g > 10 && g < 170) ++mixed[s == 1 ? 0 : 1];
      }
    }
  }
  EXPECT_GT(band[0], 50);
  EXPECT_EQ(mixed[0], 0);  // one ray: black or lit white
  // Nine: those straddling the edge (about one in three of a 4 mm band) take intermediate values.
  EXPECT_GT(mixed[1], band[1] / 6);
}

TEST(ColourCamera, SameSeedSameImageWhateverTheThreads) {
  World world(box_scenario());
  ColourCameraConfig c;
  c.noise_sigma = 4.0;
  const auto capture = [&](std::uint64_t seed) {
    ColourCamera camera(c, seed);
    camera.set_object_texture(half_black);
    return camera.capture(world);
  };
  const RgbdImage a = capture(7);
  RgbdImage b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    b = capture(7);
  }
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_NE(a.rgb, capture(8).rgb);
}

TEST(ColourCamera, RefusesBadConfigurations) {
  ColourCameraConfig c;
  c.supersample = 0;
  EXPECT_THROW(ColourCamera(c, 1), std::invalid_argument);
  c = {};
  c.intrinsics.fx = -1;
  EXPECT_THROW(ColourCamera(c, 1), std::invalid_argument);
  c = {};
  c.ambient = 1.5;
  EXPECT_THROW(ColourCamera(c, 1), std::invalid_argument);
}

}  // namespace
}  // namespace vtloc::sim
