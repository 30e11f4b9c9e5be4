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

}  // namespace
}  // namespace vtloc::sim
