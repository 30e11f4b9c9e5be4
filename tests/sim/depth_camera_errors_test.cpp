// The RGB-D camera's errors against their definitions, on a static scene: the axial noise of
// Nguyen et al. (σ_z(z) at each pixel's depth, from repeated captures), depth quantisation
// (steps of c·z²), holes (their fraction), flying pixels (edge pixels between the two depths of
// their edge, none elsewhere) and an extrinsics error (the cloud moved rigidly by exactly the
// believed camera's error).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "vtloc/sim/depth_camera.h"
#include "vtloc/sim/scenario.h"

namespace vtloc::sim {
namespace {

Scenario box_scenario() { return thesis_scenario(box_mesh(0.24, 0.17, 0.055)); }

DepthCameraConfig noiseless() {
  DepthCameraConfig c;
  c.noise_sigma = 0.0;
  return c;
}

TEST(DepthCameraErrors, AxialNoiseGrowsAsNguyenEtAlMeasured) {
  World world(box_scenario());
  DepthCameraConfig c = noiseless();
  c.axial_noise_base = 0.002;
  c.axial_noise_quadratic = 0.02;  // large, so the growth shows over the box's depths
  c.axial_noise_reference = 0.4;
  DepthCamera ideal(noiseless(), 1), noisy(c, 2);
  const DepthFrame truth = ideal.capture(world);
  // Normalised residuals (z − z_true) / σ_z(z_true) over many captures: unit spread.
  double sum = 0;
  int n = 0;
  for (int k = 0; k < 20; ++k) {
    const DepthFrame f = noisy.capture(world);
    for (std::size_t i = 0; i < f.depth.size(); ++i) {
      if (truth.labels[i] != PixelLabel::object) continue;
      const double z = truth.depth[i];
      const double sigma = 0.002 + 0.02 * (z - 0.4) * (z - 0.4);
      sum += std::pow((f.depth[i] - z) / sigma, 2);
      ++n;
    }
  }
  ASSERT_GT(n, 5000);
  EXPECT_NEAR(std::sqrt(sum / n), 1.0, 0.03);
}

TEST(DepthCameraErrors, LateralNoiseMovesPointsAcrossPixelsByTheConfiguredSpread) {
  World world(box_scenario());
  DepthCameraConfig c = noiseless();
  c.lateral_noise_px = 0.8;
  DepthCamera camera(c, 4);
  const DepthFrame f = camera.capture(world);
  const CameraIntrinsics& k = c.intrinsics;
  // Each point lies on the ray of its pixel moved by N(0, σ_px²) per axis, at its depth.
  double sum = 0;
  const std::size_t n = f.object_points.points.size();
  ASSERT_GT(n, 300u);
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3 q = c.pose.inverse_transform(f.object_points.points[i]);
    const int pixel = f.object_pixels[i];
    const double du = k.fx * q.x() / q.z() + k.cx - pixel % k.width;
    const double dv = k.fy * q.y() / q.z() + k.cy - pixel / k.width;
    sum += du * du + dv * dv;
    EXPECT_NEAR(q.z(), f.depth[pixel], 1e-5);  // the depth stays
  }
  EXPECT_NEAR(std::sqrt(sum / (2 * n)), 0.8, 0.05);
}

TEST(DepthCameraErrors, DepthIsQuantisedInStepsGrowingWithTheSquareOfTheDepth) {
  World world(box_scenario());
  DepthCameraConfig c = noiseless();
  c.depth_step = 0.01;  // 1/m: steps of 2.5 mm at 0.5 m
  DepthCamera camera(c, 1), ideal(noiseless(), 1);
  const DepthFrame f = camera.capture(world);
  const DepthFrame t = ideal.capture(world);
  int object = 0;
  for (std::size_t i = 0; i < f.depth.size(); ++i) {
    if (t.labels[i] != PixelLabel::object) continue;
    ++object;
    const double z = t.depth[i];
    const double step = 0.01 * z * z;
    EXPECT_LE(std::abs(f.depth[i] - z), 0.5 * step * 1.01 + 1e-6);
    // On the lattice of its own step (the step at the quantised depth differs by O(step²)).
    const double k = f.depth[i] / (0.01 * z * z);
    EXPECT_NEAR(k, std::round(k), 0.02);
  }
  EXPECT_GT(object, 300);
}

TEST(DepthCameraErrors, HolesRemoveTheirFractionOfTheObjectsPixels) {
  World world(box_scenario());
  DepthCameraConfig c = noiseless();
  c.holes = 0.3;
  DepthCamera camera(c, 5), ideal(noiseless(), 1);
  const std::size_t all = ideal.capture(world).object_points.points.size();
  const std::size_t kept = camera.capture(world).object_points.points.size();
  const double fraction = 1.0 - double(kept) / all;
  EXPECT_NEAR(fraction, 0.3, 4.5 * std::sqrt(0.3 * 0.7 / all));
}

TEST(DepthCameraErrors, FlyingPixelsLieBetweenTheDepthsOfTheirEdge) {
  World world(box_scenario());
  DepthCameraConfig c = noiseless();
  c.flying_pixels = 1.0;
  c.edge_jump = 0.02;
  DepthCamera camera(c, 3), ideal(noiseless(), 1);
  const DepthFrame t = ideal.capture(world);
  const DepthFrame f = camera.capture(world);
  const int w = t.width, h = t.height;
  int edges = 0, moved = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const int i = v * w + u;
      if (t.labels[i] != PixelLabel::object) continue;
      double lo = t.depth[i], hi = t.depth[i];
      bool edge = false;
      const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
      for (int n = 0; n < 4; ++n) {
        const int uu = u + du[n], vv = v + dv[n];
        if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
        const double z = t.depth[vv * w + uu];
        if (z > 0 && std::abs(z - t.depth[i]) > 0.02) {
          edge = true;
          lo = std::min(lo, z);
          hi = std::max(hi, z);
        }
      }
      if (!edge) {
        EXPECT_FLOAT_EQ(f.depth[i], t.depth[i]);
        continue;
      }
      ++edges;
      EXPECT_GE(f.depth[i], lo - 1e-6);
      EXPECT_LE(f.depth[i], hi + 1e-6);
      moved += std::abs(f.depth[i] - t.depth[i]) > 1e-4;
    }
  }
  EXPECT_GT(edges, 20);
  EXPECT_GT(moved, edges / 2);
}

TEST(DepthCameraErrors, AnExtrinsicsErrorMovesTheCloudRigidlyByTheBelievedCameraError) {
  World world(box_scenario());
  DepthCameraConfig c = noiseless();
  c.extrinsics_error.position = Vector3(0.003, -0.002, 0.005);
  c.extrinsics_error.orientation = Eigen::AngleAxisd(0.02, Vector3(0.3, 1, 0.1).normalized());
  DepthCamera camera(c, 1), ideal(noiseless(), 1);
  const auto p = camera.capture(world).object_points.points;
  const auto q = ideal.capture(world).object_points.points;
  ASSERT_EQ(p.size(), q.size());
  // believed = pose · error, so a point seen at x (true camera frame) is reported at
  // pose·error·x = (pose·error·pose⁻¹)·(pose·x).
  const Pose& pose = c.pose;
  const Pose map = pose * c.extrinsics_error * pose.inverse();
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_LT((p[i] - map.transform(q[i])).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace vtloc::sim
