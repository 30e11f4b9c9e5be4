#include "vtloc/control/trajectories.h"

#include <algorithm>

namespace vtloc::control {

namespace {
double clamp01(double s) { return std::clamp(s, 0.0, 1.0); }
}  // namespace

Vector3 MinimumJerk::position(double t) const {
  const double s = clamp01(t / duration);
  return start + delta * (s * s * s * (10.0 - 15.0 * s + 6.0 * s * s));
}

Vector3 MinimumJerk::velocity(double t) const {
  if (t <= 0.0 || t >= duration) return Vector3::Zero();
  const double s = t / duration;
  return delta * (30.0 * s * s * (1.0 - s) * (1.0 - s) / duration);
}

Vector3 ConstantVelocity::position(double t) const { return start + delta * clamp01(t / duration); }

Vector3 ConstantVelocity::velocity(double t) const {
  if (t < 0.0 || t >= duration) return Vector3::Zero();
  return delta / duration;
}

double VerticalRotation::angle(double t) const { return rate * std::clamp(t, 0.0, duration); }

Vector3 VerticalRotation::position(double t) const {
  return centre + Eigen::AngleAxisd(angle(t), Vector3::UnitZ()) * (start - centre);
}

Vector3 VerticalRotation::velocity(double t) const {
  if (t < 0.0 || t >= duration) return Vector3::Zero();
  const Vector3 r = position(t) - centre;
  return Vector3(0.0, 0.0, rate).cross(r);
}

}  // namespace vtloc::control
