#include "world_models.h"

#include <cmath>
#include <numbers>

namespace vtloc::sim::detail {

FrictionField::FrictionField(double correlation_length, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i < kWaves; ++i) {
    // Gaussian wave vectors of scale 1/length give the squared-exponential correlation
    // exp(−r²/(2 length²)).
    kx_[i] = normal(rng) / correlation_length;
    ky_[i] = normal(rng) / correlation_length;
    phase_[i] = 2.0 * std::numbers::pi * unit(rng);
  }
}

double FrictionField::operator()(double x, double y) const {
  double sum = 0.0;
  for (int i = 0; i < kWaves; ++i) sum += std::cos(kx_[i] * x + ky_[i] * y + phase_[i]);
  return std::sqrt(2.0 / kWaves) * sum;
}

ControllerReference::ControllerReference(const HandConfig& config, std::uint64_t seed)
    : lag_(config.reference_lag),
      sigma_(config.tracking_error),
      time_(config.tracking_error_time),
      rng_(seed) {}

void ControllerReference::reset(const HandCommand& command) {
  reference_ = command;
  error_.setZero();
  out_ = command;
}

const HandCommand& ControllerReference::follow(const HandCommand& command, double dt) {
  if (lag_ > 0) {
    const double a = 1.0 - std::exp(-dt / lag_);
    reference_.position.wrist += a * (command.position.wrist - reference_.position.wrist);
    reference_.position.yaw += a * (command.position.yaw - reference_.position.yaw);
    reference_.wrist_velocity += a * (command.wrist_velocity - reference_.wrist_velocity);
    reference_.yaw_rate += a * (command.yaw_rate - reference_.yaw_rate);
  } else {
    reference_.position.wrist = command.position.wrist;
    reference_.position.yaw = command.position.yaw;
    reference_.wrist_velocity = command.wrist_velocity;
    reference_.yaw_rate = command.yaw_rate;
  }
  if (sigma_ > 0 && time_ > 0) {
    std::normal_distribution<double> normal(0.0, 1.0);
    const double decay = std::exp(-dt / time_);
    const double spread = sigma_ * std::sqrt(1.0 - decay * decay);  // exact OU discretisation
    for (int i = 0; i < 3; ++i) error_[i] = decay * error_[i] + spread * normal(rng_);
  }
  out_ = reference_;
  out_.position.flexion = command.position.flexion;
  out_.position.wrist += error_;
  return out_;
}

}  // namespace vtloc::sim::detail
