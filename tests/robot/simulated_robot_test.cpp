// The simulated robot's encoder offsets, both ways: the state reads the true joints plus the
// offset, and a command that holds the state it was given asks the servos for the true joints.
#include "vtloc/robot/simulated_robot.h"

#include <gtest/gtest.h>

#include "vtloc/sim/scenario.h"

namespace vtloc::robot {
namespace {

TEST(SimulatedRobot, EncoderOffsetsApplyToTheStateAndAreUndoneForCommands) {
  sim::World world(sim::thesis_scenario(sim::box_mesh(0.24, 0.17, 0.055)));
  world.run_until(0.05);
  sim::HandJoints offset;
  offset.yaw = 0.1;
  offset.wrist = {0.01, -0.02, 0.003};
  offset.finger(sim::Finger::middle) = {0.05, -0.04};
  const sim::HandJoints q = world.hand_joints();
  sim::Contacts contacts;
  contacts.fingertips.push_back({});
  contacts.fingertips.back().finger = sim::Finger::ring;
  SimulatedEncoders encoders(offset);
  encoders.update(world);
  const control::RobotState s = simulated_state(world, encoders, contacts);
  EXPECT_EQ(s.time, world.time());
  EXPECT_LT((s.wrist.position - (q.wrist + offset.wrist)).norm(), 1e-12);
  EXPECT_NEAR(control::wrist_yaw(s.wrist), q.yaw + 0.1, 1e-12);
  EXPECT_NEAR(s.fingers[2][0], q.finger(sim::Finger::middle)[0] + 0.05, 1e-12);
  EXPECT_NEAR(s.fingers[2][1], q.finger(sim::Finger::middle)[1] - 0.04, 1e-12);
  EXPECT_EQ(s.fingers[1][0], q.finger(sim::Finger::index)[0]);
  EXPECT_TRUE(s.touching[3]);
  EXPECT_FALSE(s.touching[2]);

  control::RobotCommand hold;
  hold.wrist = s.wrist;
  hold.fingers = s.fingers;
  hold.angular_velocity = {0.3, -0.2, 0.5};  // tilt rates have no joint: only z is kept
  const sim::HandCommand c = simulated_command(hold, encoders);
  EXPECT_LT((c.position.wrist - q.wrist).norm(), 1e-12);
  EXPECT_NEAR(c.position.yaw, q.yaw, 1e-12);
  EXPECT_NEAR(c.position.finger(sim::Finger::middle)[1], q.finger(sim::Finger::middle)[1], 1e-12);
  EXPECT_EQ(c.yaw_rate, 0.5);
}

}  // namespace
}  // namespace vtloc::robot
