#pragma once
// Poses as they arrive on estimate:i and truth:i: the localizer's estimate
//   x y z qx qy qz qw phi theta psi steps   (11 numbers; the Euler angles are not read)
// or the simulator's ground truth
//   x y z qx qy qz qw                       (7 numbers)
// in metres, object frame -> root frame.
#include <cstdint>
#include <optional>

#include "vtloc/geometry/pose.h"
#include "vtloc/ports/bottle.h"

namespace vtloc::viewer {

struct PoseMessage {
  geometry::Pose pose;
  std::optional<std::uint64_t> steps;  // the estimate's filter steps (11-number layout only)
};

/// The pose in `b`. Throws std::invalid_argument with a one-line reason for any other layout,
/// a non-finite number, a position farther than `max_coordinate` from the origin or a
/// quaternion whose norm is outside [0.9, 1.1] (inside, it is normalised: senders round), or
/// steps that are not a whole number >= 0.
PoseMessage pose_from_bottle(const ports::Bottle& b, double max_coordinate);

}  // namespace vtloc::viewer
