// Four independent constant-velocity Kalman filters (x, y, z, yaw).
#include "vtloc/groundtruth/smoother.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace vtloc::groundtruth {
namespace {

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);  // [-pi, pi]
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

}  // namespace

void validate(const SmootherConfig& c) {
  const auto check = [](double v, const char* name) {
    if (!std::isfinite(v) || v <= 0.0) {
      throw std::invalid_argument(std::string("smoother: ") + name + " must be finite and > 0");
    }
  };
  check(c.position_sigma, "position_sigma");
  check(c.yaw_sigma, "yaw_sigma");
  check(c.position_acceleration, "position_acceleration");
  check(c.yaw_acceleration, "yaw_acceleration");
  check(c.initial_rate_sigma, "initial_rate_sigma");
  check(c.reset_after, "reset_after");
}

PoseSmoother::PoseSmoother(const SmootherConfig& config) : config_(config) { validate(config_); }

std::array<double, 4> PoseSmoother::rates() const {
  return {axes_[0].rate, axes_[1].rate, axes_[2].rate, axes_[3].rate};
}

geometry::Pose PoseSmoother::update(double time, const geometry::Pose& measured) {
  if (!std::isfinite(time)) throw std::invalid_argument("smoother: time must be finite");
  if (!measured.position.allFinite() || !measured.orientation.coeffs().allFinite() ||
      measured.orientation.norm() < 1e-9) {
    throw std::invalid_argument("smoother: measured pose must be finite");
  }
  if (initialised_ && !(time > last_time_)) {
    throw std::invalid_argument("smoother: time " + std::to_string(time) +
                                " is not after the last measurement (" +
                                std::to_string(last_time_) + ")");
  }
  geometry::Pose m = measured;
  m.orientation.normalize();
  const geometry::Vector3 euler = m.euler_zyx();
  const std::array<double, 4> z = {m.position.x(), m.position.y(), m.position.z(), euler[0]};
  const std::array<double, 4> r = {config_.position_sigma, config_.position_sigma,
                                   config_.position_sigma, config_.yaw_sigma};
  const std::array<double, 4> q = {config_.position_acceleration, config_.position_acceleration,
                                   config_.position_acceleration, config_.yaw_acceleration};

  if (!initialised_ || time - last_time_ > config_.reset_after) {
    for (int i = 0; i < 4; ++i) {
      axes_[i] = Axis{z[i], 0.0, r[i] * r[i], 0.0,
                      config_.initial_rate_sigma * config_.initial_rate_sigma};
    }
    initialised_ = true;
    last_time_ = time;
    return m;
  }

  const double dt = time - last_time_;
  last_time_ = time;
  for (int i = 0; i < 4; ++i) {
    Axis& a = axes_[i];
    // Predict: F = [1 dt; 0 1], Q = q^2 [dt^3/3 dt^2/2; dt^2/2 dt].
    const double q2 = q[i] * q[i];
    a.value += dt * a.rate;
    const double p00 = a.p00 + 2.0 * dt * a.p01 + dt * dt * a.p11 + q2 * dt * dt * dt / 3.0;
    const double p01 = a.p01 + dt * a.p11 + q2 * dt * dt / 2.0;
    const double p11 = a.p11 + q2 * dt;
    // Correct with H = [1 0].
    double innovation = z[i] - a.value;
    if (i == 3) innovation = wrap_angle(innovation);
    const double s = p00 + r[i] * r[i];
    const double k0 = p00 / s, k1 = p01 / s;
    a.value += k0 * innovation;
    a.rate += k1 * innovation;
    if (i == 3) a.value = wrap_angle(a.value);
    a.p00 = (1.0 - k0) * p00;
    a.p01 = (1.0 - k0) * p01;
    a.p11 = p11 - k1 * p01;
  }
  return geometry::Pose::from_euler_zyx(
      geometry::Vector3(axes_[0].value, axes_[1].value, axes_[2].value), axes_[3].value, euler[1],
      euler[2]);
}

}  // namespace vtloc::groundtruth
