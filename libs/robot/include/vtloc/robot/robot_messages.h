#pragma once
// The robot ports' messages: Bottles of key-headed lists, readable with `yarp read` and writable
// with `yarp write`, so that a bridge to a real robot (an iCub Cartesian controller for the
// wrist, the hand's control boards and fingertip skin for the fingers) can speak them.
//
//   state:o    (wrist x y z qx qy qz qw) (velocity vx vy vz wx wy wz)
//              (fingers q0 q1 ... q7) (touch t0 t1 t2 t3)
//   command:i  (wrist x y z qx qy qz qw) [(velocity vx vy vz wx wy wz)] [(fingers q0 ... q7)]
//
// Root frame, SI units (m, m/s, rad, rad/s); the quaternion is the wrist frame's orientation.
// fingers: proximal and distal flexion of thumb, index, middle and ring (in that order); touch:
// 1 where that fingertip's skin reports a contact. The state's time is the message's envelope
// Stamp (the robot's clock: simulated time in simulation). A command without velocity holds the
// pose (zero feed-forward); without fingers it leaves the finger targets as they were.
// Decoders throw std::invalid_argument with a one-line reason and never trust a peer.
#include <optional>

#include "vtloc/control/robot.h"
#include "vtloc/ports/bottle.h"

namespace vtloc::robot {

/// Writes `state` (all but its time, which travels in the envelope).
void write_state(const control::RobotState& state, ports::Bottle& out);
/// Reads a state message; `time` is the envelope's.
control::RobotState read_state(const ports::Bottle& message, double time);

struct CommandMessage {
  control::Pose wrist;
  control::Vector3 linear_velocity = control::Vector3::Zero();
  control::Vector3 angular_velocity = control::Vector3::Zero();
  std::optional<control::FingerJoints> fingers;
};
void write_command(const control::RobotCommand& command, ports::Bottle& out);
CommandMessage read_command(const ports::Bottle& message);

}  // namespace vtloc::robot
