#include "vtloc/robot/simulated_encoders.h"

#include <cmath>
#include <stdexcept>

namespace vtloc::robot {

namespace {
double quantise(double value, double step) {
  return step > 0 ? step * std::round(value / step) : value;
}
}  // namespace

SimulatedEncoders::SimulatedEncoders(sim::HandJoints offset, sim::EncoderErrors errors,
                                     std::uint64_t seed)
    : offset_(offset), errors_(errors), rng_(seed) {
  const auto& e = errors_;
  if (e.position_step < 0 || e.yaw_step < 0 || e.position_noise < 0 || e.yaw_noise < 0 ||
      e.delay < 0 || !(std::abs(e.velocity_scale_error) < 0.5)) {
    throw std::invalid_argument(
        "encoders: steps, noise and delay must be >= 0 and |velocity_scale_error| < 0.5");
  }
}

sim::HandJoints SimulatedEncoders::delayed(double t) const {
  if (t <= history_.front().time) return history_.front().joints;
  for (std::size_t i = history_.size() - 1; i > 0; --i) {
    const Sample& a = history_[i - 1];
    const Sample& b = history_[i];
    if (a.time > t) continue;
    // Linear interpolation between the samples around t.
    const double w = b.time > a.time ? (t - a.time) / (b.time - a.time) : 1.0;
    sim::HandJoints j = a.joints;
    j.wrist += w * (b.joints.wrist - a.joints.wrist);
    j.yaw += w * (b.joints.yaw - a.joints.yaw);
    for (std::size_t f = 0; f < sim::kFingerCount; ++f) {
      for (int l = 0; l < 2; ++l)
        j.flexion[f][l] += w * (b.joints.flexion[f][l] - a.joints.flexion[f][l]);
    }
    return j;
  }
  return history_.back().joints;
}

void SimulatedEncoders::update(const sim::World& world) {
  time_ = world.time();
  history_.push_back({time_, world.hand_joints()});
  // Keep what the delay needs: the newest sample at or before now − delay, and the later ones.
  while (history_.size() > 2 && history_[1].time <= time_ - errors_.delay) history_.pop_front();
  sim::HandJoints q = errors_.delay > 0 ? delayed(time_ - errors_.delay) : history_.back().joints;
  std::normal_distribution<double> normal(0.0, 1.0);
  if (errors_.position_noise > 0) {
    for (int i = 0; i < 3; ++i) q.wrist[i] += errors_.position_noise * normal(rng_);
  }
  if (errors_.yaw_noise > 0) q.yaw += errors_.yaw_noise * normal(rng_);
  for (int i = 0; i < 3; ++i) q.wrist[i] = quantise(q.wrist[i], errors_.position_step);
  q.yaw = quantise(q.yaw, errors_.yaw_step);
  q.wrist += offset_.wrist;
  q.yaw += offset_.yaw;
  for (std::size_t f = 0; f < sim::kFingerCount; ++f) {
    for (int l = 0; l < 2; ++l) q.flexion[f][l] += offset_.flexion[f][l];
  }
  reading_ = q;
}

sim::HandJoints SimulatedEncoders::joint_targets(const sim::HandJoints& encoder_targets) const {
  sim::HandJoints t = encoder_targets;
  t.wrist -= offset_.wrist;
  t.yaw -= offset_.yaw;
  for (std::size_t f = 0; f < sim::kFingerCount; ++f) {
    for (int l = 0; l < 2; ++l) t.flexion[f][l] -= offset_.flexion[f][l];
  }
  return t;
}

}  // namespace vtloc::robot
