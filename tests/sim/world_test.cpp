// Physics sanity of the simulated world: the object rests, the hand servos follow commands.
#include "vtloc/sim/world.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

namespace vtloc::sim {
namespace {

Scenario box_scenario() { return thesis_scenario(box_mesh(0.24, 0.17, 0.055)); }

double rotation_angle(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.orientation.conjugate() * b.orientation).angle();
}

TEST(World, ObjectRestsOnTheTable) {
  World world(box_scenario());
  world.run_until(0.3);  // settle the 0.5 mm drop
  const Pose settled = world.object_pose();
  // The table top is at world z 0.50, i.e. root z -0.10; the box centre is h/2 above it.
  EXPECT_NEAR(settled.position.z(), -0.10 + 0.0275, 1e-3);
  const auto start = std::chrono::steady_clock::now();
  world.run_until(2.3);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Pose rest = world.object_pose();
  EXPECT_LT((rest.position - settled.position).norm(), 1e-3);
  EXPECT_LT(rotation_angle(rest, settled), 1e-3);
  std::printf("[ rtf ] 2 s of simulated time in %.3f s wall: real-time factor %.1f\n", wall,
              2.0 / wall);
}

TEST(World, AnObjectOffTheTableLandsOnTheFloor) {
  Scenario s = box_scenario();
  World on(s);
  EXPECT_TRUE(on.object_on_table());
  // Beyond the table's near edge (root x 0.05, i.e. world x -0.05), at the table's height.
  s.object.initial_pose.position.x() = 0.20;
  World off(s);
  EXPECT_FALSE(off.object_on_table());
  off.run_until(1.5);  // a 0.5 m fall takes 0.32 s, then it settles
  const Pose landed = off.object_pose();
  const double floor_root_z = -off.root_in_world().position.z();  // world z 0
  // The box lies on the floor: its centre between its half height and its half length above.
  EXPECT_GT(landed.position.z(), floor_root_z + 0.02) << "fell through the floor";
  EXPECT_LT(landed.position.z(), floor_root_z + 0.13);
  off.run_until(2.0);
  EXPECT_LT((off.object_pose().position - landed.position).norm(), 0.01) << "still moving";
  EXPECT_FALSE(off.object_on_table());
}

TEST(World, ThesisFramesPutTheBoxInFrontOfTheRobot) {
  World world(box_scenario());
  const Pose p = world.object_pose();
  EXPECT_NEAR(p.position.x(), -0.40, 1e-9);  // x backwards: in front means negative x
  EXPECT_NEAR(p.position.y(), 0.0, 1e-9);
  // World yaw -0.97 rad of the thesis == root yaw 2.17 rad (robot turned by pi).
  const Vector3 x_world = world.root_in_world().orientation * (p.orientation * Vector3::UnitX());
  EXPECT_NEAR(std::atan2(x_world.y(), x_world.x()), 2.17 - M_PI, 1e-9);
}

TEST(World, HandFollowsWristAndFingerCommands) {
  World world(box_scenario());
  HandCommand c = world.hand_command();
  c.position.wrist += Vector3(0.02, -0.03, 0.01);
  c.position.yaw = 0.3;
  c.position.finger(Finger::index) = {0.6, 0.4};
  world.set_hand_command(c);
  world.run_until(1.0);
  const HandJoints j = world.hand_joints();
  EXPECT_LT((j.wrist - c.position.wrist).norm(), 5e-4);
  EXPECT_NEAR(j.yaw, 0.3, 2e-3);
  EXPECT_NEAR(j.finger(Finger::index)[0], 0.6, 0.01);
  EXPECT_NEAR(j.finger(Finger::index)[1], 0.4, 0.01);
}

TEST(World, AnalyticFingertipKinematicsMatchesThePhysicsModel) {
  Scenario s = box_scenario();
  s.hand.initial.yaw = 0.7;
  s.hand.initial.finger(Finger::middle) = {0.5, 0.9};
  s.hand.initial.finger(Finger::thumb) = {0.2, 1.1};
  World world(s);
  const HandJoints j = world.hand_joints();
  for (Finger f : kAllFingers) {
    const Vector3 analytic = fingertip_position(s.hand.geometry, j, f);
    EXPECT_LT((analytic - world.fingertip_centre(f)).norm(), 1e-9) << finger_name(f);
  }
}

TEST(World, RejectsBadScenarios) {
  Scenario s = box_scenario();
  s.object.mass = 0.0;
  EXPECT_THROW(World{s}, std::invalid_argument);
  s = box_scenario();
  s.object.mesh.faces.push_back({0, 1, 99});
  EXPECT_THROW(World{s}, std::invalid_argument);
}

}  // namespace
}  // namespace vtloc::sim
