#pragma once
// The simulated hand's joint encoders: the true joints of the world as a robot's encoders
// report them, with the visuo-tactile offset and the errors of sim::EncoderErrors (the joints of
// `delay` ago, noise, quantisation; the velocity's scale error is robot::SimulatedRobot's). The
// readings feed the robot state, the contacts' kinematics and the measured hand motion, so that
// all three see the same encoders; commands map back through the offset, as a joint controller
// closing its loop on these encoders would.
#include <cstdint>
#include <deque>
#include <random>

#include "vtloc/sim/world.h"
#include "vtloc/sim/world_errors.h"

namespace vtloc::robot {

class SimulatedEncoders {
 public:
  explicit SimulatedEncoders(sim::HandJoints offset = {}, sim::EncoderErrors errors = {},
                             std::uint64_t seed = 1);

  /// Samples the world's joints now and makes the reading of this instant (call once per
  /// control period, after the physics ran).
  void update(const sim::World& world);
  /// The last reading (call update once after building the world, before the first read).
  const sim::HandJoints& reading() const { return reading_; }
  double time() const { return time_; }

  /// The true joint targets that bring the encoders to `encoder_targets` (offset removed).
  sim::HandJoints joint_targets(const sim::HandJoints& encoder_targets) const;

  const sim::HandJoints& offset() const { return offset_; }
  const sim::EncoderErrors& errors() const { return errors_; }

 private:
  struct Sample {
    double time;
    sim::HandJoints joints;
  };
  sim::HandJoints delayed(double t) const;

  sim::HandJoints offset_;
  sim::EncoderErrors errors_;
  std::mt19937_64 rng_;
  std::deque<Sample> history_;
  sim::HandJoints reading_;
  double time_ = 0.0;
};

}  // namespace vtloc::robot
