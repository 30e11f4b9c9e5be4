#pragma once
// The simulated hand as a robot of libs/control: the state its encoders and fingertip skin
// report, and the joint references a command becomes. The encoders read the true joints plus the
// contact sensor's configured offsets (the visuo-tactile mismatch), in both directions: the state
// is reported in encoder coordinates and a command is a target for the encoders, so the true hand
// ends up off by the offset, as a real one would.
#include "vtloc/control/robot.h"
#include "vtloc/sim/contact_sensor.h"
#include "vtloc/sim/world.h"

namespace vtloc::robot {

/// The robot's state now; `touching` from the fingertips in `contacts`.
control::RobotState simulated_state(const sim::World& world, const sim::HandJoints& encoder_offset,
                                    const sim::Contacts& contacts);

/// The servo references of a command (its wrist yaw taken on the branch nearest the hand's).
sim::HandCommand simulated_command(const control::RobotCommand& command, const sim::World& world,
                                   const sim::HandJoints& encoder_offset);

}  // namespace vtloc::robot
