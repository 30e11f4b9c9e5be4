#include "vtloc/robot/simulated_robot_loop.h"

namespace vtloc::robot {

namespace {
// Independent streams of the robot's seed for the skin and the encoders.
constexpr std::uint64_t kSkinStream = 0x082efa98ec4e6c89ULL;
constexpr std::uint64_t kEncoderStream = 0x452821e638d01377ULL;

sim::ContactSensorConfig seeded(sim::ContactSensorConfig c, std::uint64_t seed) {
  c.seed = seed ^ kSkinStream;
  return c;
}
}  // namespace

SimulatedRobot::SimulatedRobot(sim::World& world, sim::ContactSensorConfig sensing,
                               sim::EncoderErrors encoder_errors, std::uint64_t seed)
    : world_(world),
      sensor_(world, seeded(sensing, seed)),
      encoders_(sensing.encoder_offset, encoder_errors, seed ^ kEncoderStream) {
  read();
}

void SimulatedRobot::command(const control::RobotCommand& command) {
  world_.set_hand_command(simulated_command(command, encoders_));
}

void SimulatedRobot::advance(double period) {
  world_.run_until(world_.time() + period);
  read();
}

void SimulatedRobot::read() {
  encoders_.update(world_);
  contacts_ = sensor_.read(world_, encoders_.reading());
  state_ = simulated_state(world_, encoders_, contacts_);
  velocity_.apply(state_);
  const double gain = 1.0 + encoders_.errors().velocity_scale_error;
  state_.linear_velocity *= gain;
  state_.angular_velocity *= gain;
}

}  // namespace vtloc::robot
