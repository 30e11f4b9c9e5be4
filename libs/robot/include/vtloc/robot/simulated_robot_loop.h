#pragma once
// The simulated robot as one unit, the same for vtloc-simulator and vtloc-experiment: the world
// advanced one control period at a time under the last command, then the encoders
// (robot::SimulatedEncoders: offset and encoder errors), the fingertip skin (sim::ContactSensor,
// its points from those encoders) and the encoder velocity (robot::EncoderVelocity, scaled by
// sim::EncoderErrors::velocity_scale_error) read.
#include <cstdint>

#include "vtloc/robot/encoder_velocity.h"
#include "vtloc/robot/simulated_encoders.h"
#include "vtloc/robot/simulated_robot.h"

namespace vtloc::robot {

class SimulatedRobot {
 public:
  /// `world` must outlive the robot. The skin's and the encoders' draws come from `seed`.
  SimulatedRobot(sim::World& world, sim::ContactSensorConfig sensing,
                 sim::EncoderErrors encoder_errors, std::uint64_t seed);

  /// Holds `command` (encoder coordinates) from now on.
  void command(const control::RobotCommand& command);
  /// Runs the physics for `period` seconds, then reads encoders, skin and velocity.
  void advance(double period);

  /// At the last reading: encoders, touch flags, the encoders' velocity over the last period.
  const control::RobotState& state() const { return state_; }
  const sim::Contacts& contacts() const { return contacts_; }
  /// The wrist where the last velocity's interval began (robot::EncoderVelocity).
  const control::Vector3& velocity_pivot() const { return velocity_.interval_start(); }
  const SimulatedEncoders& encoders() const { return encoders_; }
  sim::World& world() { return world_; }
  const sim::World& world() const { return world_; }

 private:
  void read();

  sim::World& world_;
  sim::ContactSensor sensor_;
  SimulatedEncoders encoders_;
  EncoderVelocity velocity_;
  sim::Contacts contacts_;
  control::RobotState state_;
};

}  // namespace vtloc::robot
