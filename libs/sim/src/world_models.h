#pragma once
// The world's own random models of a robot's imperfections: the friction field along the table
// and the Cartesian controller's lagging, wandering reference (sim::HandConfig, sim::TableConfig).
#include <array>
#include <random>

#include "vtloc/sim/world.h"

namespace vtloc::sim::detail {

/// A smooth random field of zero mean and unit variance over the plane: the sum of cosines of
/// random directions, wavelengths around 2π·length and phases (a Gaussian field in the limit).
class FrictionField {
 public:
  FrictionField() = default;
  FrictionField(double correlation_length, std::uint64_t seed);
  double operator()(double x, double y) const;

 private:
  static constexpr int kWaves = 16;
  std::array<double, kWaves> kx_{}, ky_{}, phase_{};
};

/// The wrist's reference as a Cartesian controller makes it: the commanded position, yaw and
/// feed-forward velocities through a first-order lag, plus an Ornstein–Uhlenbeck position error.
class ControllerReference {
 public:
  ControllerReference(const HandConfig& config, std::uint64_t seed);
  /// Advances by dt towards `command` and returns the servo's reference (fingers pass through).
  const HandCommand& follow(const HandCommand& command, double dt);
  void reset(const HandCommand& command);
  const HandCommand& last() const { return out_; }

 private:
  double lag_, sigma_, time_;
  std::mt19937_64 rng_;
  HandCommand reference_;
  Vector3 error_ = Vector3::Zero();
  HandCommand out_;
};

}  // namespace vtloc::sim::detail
