// Sensor geometry: camera and thesis-cloud points lie on the object at its ground-truth pose,
// occluded parts give no points, contacts appear only when fingertips touch and their points
// agree with the physics' contact points within the kinematic error.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"
#include "vtloc/sim/depth_camera.h"
#include "vtloc/sim/thesis_cloud.h"

namespace vtloc::sim {
namespace {

using test::box_face_normal;
using test::box_surface_distance;
using test::kThesisBox;

Scenario box_scenario() { return thesis_scenario(box_mesh(0.24, 0.17, 0.055)); }

double rms_distance(const Pose& pose, const std::vector<Vector3>& points) {
  double sum = 0.0;
  for (const auto& p : points) sum += std::pow(box_surface_distance(pose, kThesisBox, p), 2);
  return std::sqrt(sum / points.size());
}

TEST(DepthCamera, NoiselessPointsLieOnTheObjectSurface) {
  World world(box_scenario());
  DepthCameraConfig config;
  config.noise_sigma = 0.0;
  DepthCamera camera(config, 1);
  const DepthFrame frame = camera.capture(world);
  const Pose truth = world.object_pose();
  ASSERT_GT(frame.object_points.points.size(), 300u);
  for (const auto& p : frame.object_points.points) {
    ASSERT_LT(box_surface_distance(truth, kThesisBox, p), 1e-6);
  }
  // Points the camera did not label as the object are not on it (table or floor).
  int scene = 0;
  for (std::size_t i = 0; i < frame.labels.size(); ++i)
    scene += frame.labels[i] == PixelLabel::scene;
  EXPECT_GT(scene, 1000);
}

TEST(DepthCamera, NoiseHasTheConfiguredSpread) {
  World world(box_scenario());
  DepthCameraConfig config;
  config.noise_sigma = 0.002;
  DepthCamera camera(config, 7);
  const auto points = camera.capture(world).object_points.points;
  // Isotropic noise: the distance to the surface is the normal component, RMS sigma (a bit less
  // near edges, where the nearest face changes).
  const double rms = rms_distance(world.object_pose(), points);
  EXPECT_GT(rms, 0.7 * config.noise_sigma);
  EXPECT_LT(rms, 1.2 * config.noise_sigma);
}

// Slab test: does the segment a-b cross the oriented box (centre, axes, half sizes)?
bool segment_hits_box(const Vector3& a, const Vector3& b, const Vector3& centre,
                      const Eigen::Matrix3d& axes, const Vector3& half) {
  const Vector3 o = axes.transpose() * (a - centre);
  const Vector3 d = axes.transpose() * (b - a);
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (std::abs(o[i]) > half[i]) return false;
      continue;
    }
    double ta = (-half[i] - o[i]) / d[i], tb = (half[i] - o[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

TEST(DepthCamera, OutliersMoveAlongTheirRayWithinTheRange) {
  World world(box_scenario());
  DepthCameraConfig config;
  config.noise_sigma = 0.0;
  config.outlier_fraction = 1.0;
  config.outlier_range = 0.05;
  DepthCamera camera(config, 5);
  const DepthFrame frame = camera.capture(world);
  const auto& points = frame.object_points.points;
  ASSERT_GT(points.size(), 300u);
  const CameraIntrinsics& k = config.intrinsics;
  int far = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vector3& p = points[i];
    const double d = box_surface_distance(world.object_pose(), kThesisBox, p);
    ASSERT_LT(d, 0.05 + 1e-9);
    far += d > 0.005;
    // Still on its pixel's ray.
    const int u = frame.object_pixels[i] % k.width, v = frame.object_pixels[i] / k.width;
    const Vector3 ray =
        (config.pose.orientation * Vector3((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0)).normalized();
    ASSERT_LT((p - config.pose.position).cross(ray).norm(), 1e-9);
  }
  EXPECT_GT(far, static_cast<int>(points.size()) / 2);
}

TEST(DepthCamera, LookAtPointsTheOpticalAxisAtTheTarget) {
  const Vector3 eye(-0.06, -0.034, 0.33), target(-0.4, 0.0, -0.07);
  const Pose p = look_at(eye, target);
  EXPECT_LT((p.orientation * Vector3::UnitZ() - (target - eye).normalized()).norm(), 1e-12);
  EXPECT_NEAR((p.orientation * Vector3::UnitX()).z(), 0.0, 1e-12);  // image rows horizontal
  EXPECT_LT((p.orientation * Vector3::UnitY()).z(), 0.0);           // image y points down
  EXPECT_THROW(look_at(eye, eye), std::invalid_argument);
}

TEST(DepthCamera, TheHandHidesThePartOfTheObjectBehindIt) {
  DepthCameraConfig config;
  config.noise_sigma = 0.0;
  Scenario s = box_scenario();
  const std::size_t visible = [&] {
    World world(s);
    DepthCamera camera(config, 1);
    return camera.capture(world).object_points.points.size();
  }();
  // Put the palm on the line of sight, 60 % of the way from the eye to the box centre.
  const Vector3 eye = config.pose.position;
  const Vector3 centre(-0.40, 0.0, -0.0725);
  const HandGeometry& hand = s.hand.geometry;
  s.hand.initial.wrist = eye + 0.6 * (centre - eye) - hand.palm_centre;
  World world(s);
  DepthCamera camera(config, 1);
  const DepthFrame frame = camera.capture(world);
  int hand_pixels = 0;
  for (auto l : frame.labels) hand_pixels += l == PixelLabel::hand;
  EXPECT_GT(hand_pixels, 100);
  EXPECT_LT(frame.object_points.points.size() + 100, visible);
  const HandJoints j = world.hand_joints();
  const Eigen::Matrix3d axes = Eigen::AngleAxisd(j.yaw, Vector3::UnitZ()).toRotationMatrix();
  const Vector3 palm = j.wrist + axes * hand.palm_centre;
  for (const auto& p : frame.object_points.points) {
    ASSERT_FALSE(segment_hits_box(eye, p, palm, axes, hand.palm_half_size))
        << "an object point is seen through the palm";
  }
}

TEST(ThesisCloud, PointsLieOnFacesThatFaceTheObserver) {
  World world(box_scenario());
  ThesisCloudConfig config;
  config.noise_sigma = 0.0;
  ThesisCloud cloud(config, 3);
  const PointCloud c = cloud.sample(world);
  const Pose truth = world.object_pose();
  ASSERT_EQ(c.points.size(), 100u);
  int top = 0;
  for (const auto& p : c.points) {
    ASSERT_LT(box_surface_distance(truth, kThesisBox, p), 1e-9);
    const Vector3 n = box_face_normal(truth, kThesisBox, p);
    ASSERT_GT(n.dot(config.observer - p), 0.0) << "a point on a face turned away";
    top += n.z() > 0.9;
  }
  // The observer is above the box: the top face (largest visible area) gets most points.
  EXPECT_GT(top, 50);
}

TEST(ThesisCloud, NoiseAndPeriodAreTheThesisOnes) {
  World world(box_scenario());
  ThesisCloud cloud({}, 11);
  PointCloud c;
  ASSERT_TRUE(cloud.poll(world, c));
  EXPECT_EQ(c.points.size(), 100u);
  const double rms = rms_distance(world.object_pose(), c.points);
  EXPECT_GT(rms, 0.6 * 0.0055);
  EXPECT_LT(rms, 1.4 * 0.0055);
  world.run_until(0.2);
  EXPECT_FALSE(cloud.poll(world, c));
  world.run_until(0.5);
  EXPECT_TRUE(cloud.poll(world, c));
}

TEST(Contacts, NoneWhileTheHandIsAway) {
  test::Rig rig(box_scenario());
  for (int i = 0; i < 50; ++i) {
    rig.world.step(10);
    ASSERT_TRUE(rig.sensor.read(rig.world).fingertips.empty());
  }
}

TEST(Contacts, PointsMatchThePhysicsContactsWithPerfectKinematics) {
  test::Rig rig(box_scenario());
  rig.world.run_until(0.2);
  rig.controller.approach(rig.world.object_pose());
  rig.run(20.0);
  ASSERT_TRUE(rig.controller.approach_done()) << rig.controller.message();
  const Contacts c = rig.sensor.read(rig.world);
  ASSERT_GE(c.fingertips.size(), 3u);
  const Pose truth = rig.world.object_pose();
  const double radius = rig.world.scenario().hand.geometry.tip_radius;
  for (const auto& f : c.fingertips) {
    EXPECT_LT((f.point - f.true_point).norm(), 1e-3) << finger_name(f.finger);
    EXPECT_LT(box_surface_distance(truth, kThesisBox, f.true_point), 1e-3);
    // The tip sphere touches the box: its centre is one radius from the surface.
    EXPECT_NEAR(box_surface_distance(truth, kThesisBox, f.tip_centre), radius, 1e-3);
    EXPECT_LT((f.tip_centre - rig.world.fingertip_centre(f.finger)).norm(), 1e-9);
  }
}

TEST(Contacts, EncoderOffsetsMoveThePointsByTheKinematicError) {
  ContactSensorConfig k;
  const double offset = 3.0 * M_PI / 180.0;
  k.encoder_offset.yaw = offset;
  test::Rig rig(box_scenario(), {}, k);
  rig.world.run_until(0.2);
  rig.controller.approach(rig.world.object_pose());
  rig.run(20.0);
  ASSERT_TRUE(rig.controller.approach_done()) << rig.controller.message();
  const Contacts c = rig.sensor.read(rig.world);
  ASSERT_GE(c.fingertips.size(), 3u);
  const HandJoints truth = rig.world.hand_joints();
  const HandGeometry& hand = rig.world.scenario().hand.geometry;
  HandJoints offset_joints = truth;
  offset_joints.yaw += offset;
  for (const auto& f : c.fingertips) {
    // Independent kinematics: the analytic model at the offset encoders.
    const Vector3 expected_tip = fingertip_position(hand, offset_joints, f.finger);
    EXPECT_LT((f.tip_centre - expected_tip).norm(), 1e-9);
    const double error = (expected_tip - fingertip_position(hand, truth, f.finger)).norm();
    EXPECT_GT(error, 0.003);
    EXPECT_NEAR((f.point - f.true_point).norm(), error, 1e-3) << finger_name(f.finger);
  }
}

}  // namespace
}  // namespace vtloc::sim
