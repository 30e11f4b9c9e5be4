#include "vtloc/robot/simulated_robot.h"

namespace vtloc::robot {

control::RobotState simulated_state(const sim::World& world, const SimulatedEncoders& encoders,
                                    const sim::Contacts& contacts) {
  const sim::HandJoints& q = encoders.reading();
  const sim::HandJoints v = world.hand_joint_velocities();
  control::RobotState s;
  s.time = world.time();
  s.wrist = control::wrist_pose(q.wrist, q.yaw);
  s.linear_velocity = v.wrist;
  s.angular_velocity = {0.0, 0.0, v.yaw};
  for (std::size_t f = 0; f < sim::kFingerCount; ++f) {
    for (int l = 0; l < 2; ++l) s.fingers[f][l] = q.flexion[f][l];
  }
  for (const auto& c : contacts.fingertips) s.touching[static_cast<std::size_t>(c.finger)] = true;
  return s;
}

sim::HandCommand simulated_command(const control::RobotCommand& command,
                                   const SimulatedEncoders& encoders) {
  sim::HandJoints target;
  target.wrist = command.wrist.position;
  target.yaw = control::wrist_yaw(command.wrist, encoders.reading().yaw);
  for (std::size_t f = 0; f < sim::kFingerCount; ++f) {
    for (int l = 0; l < 2; ++l) target.flexion[f][l] = command.fingers[f][l];
  }
  sim::HandCommand c;
  c.position = encoders.joint_targets(target);
  // The wrist turns about the vertical only: the other angular components have no joint.
  c.wrist_velocity = command.linear_velocity;
  c.yaw_rate = command.angular_velocity.z();
  return c;
}

}  // namespace vtloc::robot
