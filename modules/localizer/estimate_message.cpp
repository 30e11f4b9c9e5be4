#include "estimate_message.h"

namespace vtloc::localizer {

void append_estimate(ports::Bottle& b, const geometry::Pose& pose, std::uint64_t steps) {
  const auto& p = pose.position;
  const auto& q = pose.orientation;
  const geometry::Vector3 e = pose.euler_zyx();
  for (double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w(), e[0], e[1], e[2]})
    b.addFloat64(v);
  b.addInt64(static_cast<std::int64_t>(steps));
}

std::optional<DecodedEstimate> decode_estimate(const ports::Bottle& b, std::size_t offset) {
  if (b.size() < offset + kEstimateFields) return std::nullopt;
  for (std::size_t i = 0; i < kEstimateFields; ++i)
    if (!b.get(offset + i).isNumber()) return std::nullopt;
  auto at = [&](std::size_t i) { return b.get(offset + i).asFloat64(); };
  DecodedEstimate d;
  d.pose.position = {at(0), at(1), at(2)};
  d.pose.orientation = Eigen::Quaterniond(at(6), at(3), at(4), at(5));
  if (!(d.pose.orientation.norm() > 0.5)) return std::nullopt;
  d.pose.orientation.normalize();
  d.steps = static_cast<std::uint64_t>(b.get(offset + 10).asInt64());
  return d;
}

}  // namespace vtloc::localizer
