#pragma once
// The simulated hand as a robot of libs/control: the state its encoders and fingertip skin
// report, and the joint references a command becomes. The encoders (robot::SimulatedEncoders)
// read the true joints with the configured offset (the visuo-tactile mismatch) and errors, in
// both directions: the state is reported in encoder coordinates and a command is a target for
// the encoders, so the true hand ends up off by the offset, as a real one would.
#include "vtloc/control/robot.h"
#include "vtloc/robot/simulated_encoders.h"
#include "vtloc/sim/contact_sensor.h"
#include "vtloc/sim/world.h"

namespace vtloc::robot {

/// The robot's state at the encoders' last reading; `touching` from the fingertips in
/// `contacts`; the velocity is the world's joint velocity (robot::SimulatedRobot replaces it by
/// the encoders' finite difference, robot::EncoderVelocity).
control::RobotState simulated_state(const sim::World& world, const SimulatedEncoders& encoders,
                                    const sim::Contacts& contacts);

/// The servo references of a command (its wrist yaw taken on the branch nearest the hand's).
sim::HandCommand simulated_command(const control::RobotCommand& command,
                                   const SimulatedEncoders& encoders);

}  // namespace vtloc::robot
