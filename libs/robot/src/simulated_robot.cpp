#include "vtloc/robot/simulated_robot.h"

namespace vtloc::robot {

control::RobotState simulated_state(const sim::World& world, const sim::HandJoints& encoder_offset,
                                    const sim::Contacts& contacts) {
  const sim::HandJoints q = world.hand_joints();
  const sim::HandJoints v = world.hand_joint_velocities();
  control::RobotState s;
  s.time = world.time();
  double yaw = q.yaw + encoder_offset.yaw;
  s.wrist = control::wrist_pose(q.wrist + encoder_offset.wrist, yaw);
  s.linear_velocity = v.wrist;
  s.angular_velocity = {0.0, 0.0, v.yaw};
  for (std::size_t f = 0; f < sim::kFingerCount; ++f) {
    for (int l = 0; l < 2; ++l) s.fingers[f][l] = q.flexion[f][l] + encoder_offset.flexion[f][l];
  }
  for (const auto& c : contacts.fingertips) s.touching[static_cast<std::size_t>(c.finger)] = true;
  return s;
}

sim::HandCommand simulated_command(const control::RobotCommand& command, const sim::World& world,
                                   const sim::HandJoints& encoder_offset) {
  const sim::HandJoints q = world.hand_joints();
  sim::HandCommand c;
  c.position.wrist = command.wrist.position - encoder_offset.wrist;
  c.position.yaw =
      control::wrist_yaw(command.wrist, q.yaw + encoder_offset.yaw) - encoder_offset.yaw;
  for (std::size_t f = 0; f < sim::kFingerCount; ++f) {
    for (int l = 0; l < 2; ++l)
      c.position.flexion[f][l] = command.fingers[f][l] - encoder_offset.flexion[f][l];
  }
  // The wrist turns about the vertical only: the other angular components have no joint.
  c.wrist_velocity = command.linear_velocity;
  c.yaw_rate = command.angular_velocity.z();
  return c;
}

}  // namespace vtloc::robot
