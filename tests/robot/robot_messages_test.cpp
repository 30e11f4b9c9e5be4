// The robot ports' messages against their text form written out by hand (what `yarp read`
// shows and `yarp write` sends), and every kind of malformed message refused with a reason.
#include "vtloc/robot/robot_messages.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vtloc::robot {
namespace {

TEST(RobotMessages, StateReadsTheDocumentedTextForm) {
  const ports::Bottle b(
      "(wrist 0.1 -0.2 0.3 0 0 0.6 0.8) (velocity 0.01 0.02 0.03 0 0 -0.5) "
      "(fingers 0 0.1 0.2 0.3 0.4 0.5 0.6 0.7) (touch 0 1 1 0)");
  const control::RobotState s = read_state(b, 12.5);
  EXPECT_EQ(s.time, 12.5);
  EXPECT_EQ(s.wrist.position, control::Vector3(0.1, -0.2, 0.3));
  // (0, 0, 0.6, 0.8) is a rotation of 2 atan2(0.6, 0.8) about z.
  EXPECT_NEAR(control::wrist_yaw(s.wrist), 2 * std::atan2(0.6, 0.8), 1e-12);
  EXPECT_EQ(s.linear_velocity, control::Vector3(0.01, 0.02, 0.03));
  EXPECT_EQ(s.angular_velocity, control::Vector3(0, 0, -0.5));
  EXPECT_EQ(s.fingers[2][0], 0.4);  // middle proximal: the fifth number
  EXPECT_EQ(s.fingers[3][1], 0.7);
  EXPECT_FALSE(s.touching[0]);
  EXPECT_TRUE(s.touching[1]);
  EXPECT_TRUE(s.touching[2]);
  EXPECT_FALSE(s.touching[3]);
}

TEST(RobotMessages, WrittenStateAndCommandHaveTheDocumentedShape) {
  control::RobotState s;
  s.wrist = control::wrist_pose({1, 2, 3}, 0.0);
  s.touching[3] = true;
  ports::Bottle b;
  write_state(s, b);
  EXPECT_EQ(b.toString(),
            "(wrist 1.0 2.0 3.0 0.0 0.0 0.0 1.0) (velocity 0.0 0.0 0.0 0.0 0.0 0.0) "
            "(fingers 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0) (touch 0 0 0 1)");
  control::RobotCommand c;
  c.wrist = control::wrist_pose({1, 2, 3}, 0.0);
  c.linear_velocity = {0.5, 0, 0};
  c.fingers[1] = {0.25, 0.5};
  write_command(c, b);
  EXPECT_EQ(b.toString(),
            "(wrist 1.0 2.0 3.0 0.0 0.0 0.0 1.0) (velocity 0.5 0.0 0.0 0.0 0.0 0.0) "
            "(fingers 0.0 0.0 0.25 0.5 0.0 0.0 0.0 0.0)");
}

TEST(RobotMessages, CommandGroupsBeyondTheWristAreOptional) {
  const CommandMessage c = read_command(ports::Bottle("(wrist 0.1 0.2 0.3 0 0 0 1)"));
  EXPECT_EQ(c.wrist.position, control::Vector3(0.1, 0.2, 0.3));
  EXPECT_EQ(c.linear_velocity.norm(), 0.0);
  EXPECT_FALSE(c.fingers.has_value());
  const CommandMessage f = read_command(ports::Bottle(
      "(fingers 1 2 3 4 5 6 7 8) (wrist 0.1 0.2 0.3 0 0 0 1) (velocity 1 0 0 0 0 2)"));
  ASSERT_TRUE(f.fingers.has_value());
  EXPECT_EQ((*f.fingers)[3][1], 8.0);
  EXPECT_EQ(f.angular_velocity.z(), 2.0);
}

TEST(RobotMessages, MalformedMessagesAreRefusedWithAReason) {
  const char* bad_commands[] = {
      "",                                       // no wrist
      "(wrist 1 2 3)",                          // too few numbers
      "(wrist 1 2 3 0 0 0 1 9)",                // too many
      "(wrist 1 2 three 0 0 0 1)",              // not a number
      "(wrist 1 2 3 0 0 0 2)",                  // not a unit quaternion
      "(wrist 1 2 3 0 0 0 0)",                  // zero quaternion
      "(wrist 1 2 3 0 0 0 1) (velocity 1 2)",   // short velocity
      "(wrist 1 2 3 0 0 0 1) (fingers 1 2 3)",  // short fingers
  };
  for (const char* text : bad_commands) {
    try {
      read_command(ports::Bottle(text));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_GT(std::string(e.what()).size(), 5u) << text;
    }
  }
  ports::Bottle nan_cmd;
  ports::Bottle& w = nan_cmd.addList();
  w.addString("wrist");
  for (double v : {1.0, std::nan(""), 3.0, 0.0, 0.0, 0.0, 1.0}) w.addFloat64(v);
  EXPECT_THROW(read_command(nan_cmd), std::invalid_argument);
  const std::string good =
      "(wrist 0 0 0 0 0 0 1) (velocity 0 0 0 0 0 0) (fingers 0 0 0 0 0 0 0 0) (touch 0 0 0 0)";
  EXPECT_NO_THROW(read_state(ports::Bottle(good), 0.0));
  EXPECT_THROW(read_state(ports::Bottle(good), std::nan("")), std::invalid_argument);
  EXPECT_THROW(read_state(ports::Bottle("(wrist 0 0 0 0 0 0 1) (velocity 0 0 0 0 0 0) "
                                        "(fingers 0 0 0 0 0 0 0 0) (touch 0 2 0 0)"),
                          0.0),
               std::invalid_argument);
  EXPECT_THROW(read_state(ports::Bottle("(wrist 0 0 0 0 0 0 1) (fingers 0 0 0 0 0 0 0 0) "
                                        "(touch 0 0 0 0)"),
                          0.0),
               std::invalid_argument);  // no velocity
}

}  // namespace
}  // namespace vtloc::robot
