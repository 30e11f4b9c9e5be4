#pragma once
// Reference trajectories of the thesis's control phases (pure functions of time).
#include "vtloc/geometry/pose.h"

namespace vtloc::control {

using geometry::Vector3;

/// Minimum-jerk profile p(t) = p0 + delta * (10 s^3 - 15 s^4 + 6 s^5), s = clamp(t / T, 0, 1):
/// zero velocity and acceleration at both ends.
struct MinimumJerk {
  Vector3 start = Vector3::Zero();
  Vector3 delta = Vector3::Zero();
  double duration = 1.0;

  Vector3 position(double t) const;
  Vector3 velocity(double t) const;
};

/// Constant velocity delta / T for t in [0, T), zero afterwards.
struct ConstantVelocity {
  Vector3 start = Vector3::Zero();
  Vector3 delta = Vector3::Zero();
  double duration = 1.0;

  Vector3 position(double t) const;
  Vector3 velocity(double t) const;
};

/// A point turning about the vertical through `centre` at `rate` (rad/s) for `duration` s:
/// r(t) = Rz(rate t) (p0 - centre), velocity (0, 0, rate) x r(t).
struct VerticalRotation {
  Vector3 centre = Vector3::Zero();
  Vector3 start = Vector3::Zero();
  double rate = 0.0;
  double duration = 1.0;

  double angle(double t) const;
  Vector3 position(double t) const;
  Vector3 velocity(double t) const;
};

}  // namespace vtloc::control
