#pragma once
// One particle of the unscented particle filter: a pose, the covariance of its UKF proposal (in
// the tangent space, root frame) and a log-weight.
#include <vector>

#include "vtloc/geometry/pose.h"

namespace vtloc::mupf {

struct Particle {
  geometry::Pose state;
  geometry::Matrix6 covariance = geometry::Matrix6::Identity() * 1e-4;
  double log_weight = 0.0;
};

using ParticleSet = std::vector<Particle>;

}  // namespace vtloc::mupf
