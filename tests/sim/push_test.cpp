// Physics of the thesis phases: the hand approaches the box and drags it as physics says.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "test_support.h"

namespace vtloc::sim {
namespace {

using test::Rig;

TEST(Push, ApproachThenPushDragsTheBoxTowardsTheRobot) {
  const Scenario s = thesis_scenario(box_mesh(0.24, 0.17, 0.055));
  Rig rig(s);
  rig.world.run_until(0.2);
  const Pose start = rig.world.object_pose();
  rig.controller.approach(start);
  rig.run(20.0);
  ASSERT_TRUE(rig.controller.approach_done()) << rig.controller.message();
  const Pose before = rig.world.object_pose();
  EXPECT_LT((before.position - start.position).norm(), 0.005);
  const auto t0 = std::chrono::steady_clock::now();
  const double sim0 = rig.world.time();
  rig.controller.push();
  rig.run(6.0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Pose after = rig.world.object_pose();
  const Vector3 moved = after.position - before.position;
  std::printf("[ push ] displacement %.4f %.4f %.4f m; real-time factor %.1f\n", moved.x(),
              moved.y(), moved.z(), (rig.world.time() - sim0) / wall);
  EXPECT_GT(moved.x(), 0.10);
  EXPECT_LT(moved.x(), 0.19);
  EXPECT_NEAR(after.position.z(), before.position.z(), 0.002);
}

TEST(Push, CornerApproachThenRotationTurnsTheBoxClockwise) {
  const Scenario s = thesis_scenario(box_mesh(0.24, 0.17, 0.055));
  Rig rig(s);
  rig.world.run_until(0.2);
  const Pose start = rig.world.object_pose();
  rig.controller.approach(start, /*corner=*/true);
  rig.run(20.0);
  ASSERT_TRUE(rig.controller.approach_done()) << rig.controller.message();
  const Pose before = rig.world.object_pose();
  rig.controller.rotate(before);
  rig.run(6.0);
  const Pose after = rig.world.object_pose();
  const double yaw = Eigen::AngleAxisd(before.orientation.conjugate() * after.orientation).angle() *
                     ((before.orientation.conjugate() * after.orientation).z() < 0 ? -1 : 1);
  std::printf("[ rotate ] yaw change %.1f deg (commanded -60), centre moved %.1f mm\n",
              yaw * 180 / M_PI, 1000 * (after.position - before.position).norm());
  EXPECT_LT(yaw, -20.0 * M_PI / 180.0);
  EXPECT_GT(yaw, -75.0 * M_PI / 180.0);
}

TEST(Controller, PushIsRefusedWithoutAnApproach) {
  const Scenario s = thesis_scenario(box_mesh(0.24, 0.17, 0.055));
  HandController c(s.hand.geometry, {}, s.object.mesh);
  c.push();
  const auto out = c.update(0.0, s.hand.initial, {});
  EXPECT_EQ(out.phase, Phase::idle);
  EXPECT_FALSE(out.tactile);
  EXPECT_FALSE(c.message().empty());
}

TEST(Controller, ApproachPlanReachesBeyondTheFarFace) {
  const Scenario s = thesis_scenario(box_mesh(0.24, 0.17, 0.055));
  ControllerConfig config;
  HandController c(s.hand.geometry, config, s.object.mesh);
  Pose estimate;
  estimate.position = {-0.40, 0.0, -0.0725};
  estimate.orientation = Eigen::AngleAxisd(2.17, Vector3::UnitZ());
  const ApproachPlan plan = c.plan_approach(estimate, false);
  // Box axes at yaw 2.17: the +y axis (-0.83, -0.56) is the most "away from the robot" (-x).
  const Vector3 y_axis = estimate.orientation * Vector3::UnitY();
  EXPECT_LT((plan.face_normal - y_axis).norm(), 1e-9);
  EXPECT_NEAR(plan.top, -0.045, 1e-9);
  // Fingers point along the face normal.
  EXPECT_LT((finger_direction(plan.yaw) - plan.face_normal).norm(), 1e-9);
  EXPECT_NEAR((plan.knuckle - estimate.position).dot(plan.face_normal),
              0.085 + config.knuckle_outset, 1e-9);
  // Corner: shifted a quarter of the 0.24 m edge, on the side the clockwise turn pulls.
  const ApproachPlan corner = c.plan_approach(estimate, true);
  const Vector3 shift = corner.knuckle - plan.knuckle;
  EXPECT_NEAR(shift.norm(), 0.06, 1e-9);
  const Vector3 pull = Vector3(0, 0, config.rotate_rate).cross(corner.knuckle - estimate.position);
  EXPECT_LT(pull.dot(plan.face_normal), 0.0);
}

}  // namespace
}  // namespace vtloc::sim
