#pragma once
// Small rigid-transform helpers on geometry::Pose (header-only, used inside libs/sim).
#include "vtloc/geometry/pose.h"

namespace vtloc::sim::detail {

inline geometry::Pose compose(const geometry::Pose& a, const geometry::Pose& b) {
  geometry::Pose out;
  out.orientation = (a.orientation * b.orientation).normalized();
  out.position = a.orientation * b.position + a.position;
  return out;
}

inline geometry::Pose inverse(const geometry::Pose& a) {
  geometry::Pose out;
  out.orientation = a.orientation.conjugate();
  out.position = -(out.orientation * a.position);
  return out;
}

}  // namespace vtloc::sim::detail
