#pragma once
// The estimate as it goes out on estimate:o and in RPC replies:
//   x y z qx qy qz qw phi theta psi steps
// (metres; unit quaternion; Euler ZYX in radians, R = Rz(phi) Ry(theta) Rx(psi); filter steps
// since the last reset), so `yarp read` shows one flat line and readers index it directly.
#include <cstdint>
#include <optional>

#include "vtloc/geometry/pose.h"
#include "vtloc/ports/bottle.h"

namespace vtloc::localizer {

inline constexpr std::size_t kEstimateFields = 11;

/// Appends the 11 fields to `b`.
void append_estimate(ports::Bottle& b, const geometry::Pose& pose, std::uint64_t steps);

/// The pose and step count back from the first 11 items of `b` starting at `offset`; nullopt
/// when they are missing or not numbers (readers' side, used by tests and tools).
struct DecodedEstimate {
  geometry::Pose pose;
  std::uint64_t steps = 0;
};
std::optional<DecodedEstimate> decode_estimate(const ports::Bottle& b, std::size_t offset = 0);

}  // namespace vtloc::localizer
