#pragma once
// Constant-velocity Kalman smoothing of ground-truth poses on x, y, z and yaw (as in the
// original set-up: the board pose is noisy frame to frame, the object moves smoothly).
// Each of x, y, z, yaw is an independent [value, rate] filter with continuous white-noise
// acceleration; yaw is the phi of the Euler ZYX angles (geometry/pose.h), its innovations
// wrapped to (-pi, pi]. The other two Euler angles (theta, psi) are passed through from the
// latest measurement.
#include <array>

#include "vtloc/geometry/pose.h"

namespace vtloc::groundtruth {

struct SmootherConfig {
  double position_sigma = 0.002;       ///< measurement noise of x, y, z, m
  double yaw_sigma = 0.01;             ///< measurement noise of yaw, rad
  double position_acceleration = 0.1;  ///< white-noise acceleration density, m/s^2/sqrt(Hz)
  double yaw_acceleration = 0.5;       ///< white-noise angular acceleration density
  double initial_rate_sigma = 1.0;     ///< prior std of the rates at the first measurement
  double reset_after = 1.0;            ///< a gap longer than this (s) restarts the filter
};

/// Throws std::invalid_argument naming the first field that is not finite and > 0.
void validate(const SmootherConfig& config);

class PoseSmoother {
 public:
  explicit PoseSmoother(const SmootherConfig& config = {});

  /// Filters the measurement taken at `time` (s, strictly increasing) and returns the smoothed
  /// pose. The first measurement (and the first after a gap > reset_after) is returned as is.
  /// Throws std::invalid_argument for a non-finite time or pose, or a time not after the last.
  geometry::Pose update(double time, const geometry::Pose& measured);
  void reset() { initialised_ = false; }
  bool initialised() const { return initialised_; }
  /// Estimated rates (dx/dt, dy/dt, dz/dt, dyaw/dt) after the last update.
  std::array<double, 4> rates() const;

 private:
  struct Axis {
    double value = 0, rate = 0;
    double p00 = 0, p01 = 0, p11 = 0;  // covariance of [value, rate]
  };
  SmootherConfig config_;
  bool initialised_ = false;
  double last_time_ = 0;
  std::array<Axis, 4> axes_{};
};

}  // namespace vtloc::groundtruth
