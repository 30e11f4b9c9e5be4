#include "pose_message.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vtloc::viewer {

PoseMessage pose_from_bottle(const ports::Bottle& b, double max_coordinate) {
  if (b.size() != 7 && b.size() != 11) {
    throw std::invalid_argument(
        "a pose needs 7 numbers (x y z qx qy qz qw) or the estimate's 11, got " +
        std::to_string(b.size()) + " items");
  }
  double v[7];
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (!b.get(i).isNumber()) {
      throw std::invalid_argument("item " + std::to_string(i) +
                                  " is not a number: " + b.get(i).toString().substr(0, 40));
    }
    if (i < 7) v[i] = b.get(i).asFloat64();
    if (!std::isfinite(b.get(i).asFloat64()))
      throw std::invalid_argument("item " + std::to_string(i) + " is not finite");
  }
  geometry::Pose pose;
  pose.position = {v[0], v[1], v[2]};
  if (pose.position.norm() > max_coordinate) {
    throw std::invalid_argument("position farther than max_coordinate " +
                                std::to_string(max_coordinate) + " m from the origin");
  }
  const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  const double n = q.norm();
  if (!(n >= 0.9 && n <= 1.1))
    throw std::invalid_argument("quaternion norm " + std::to_string(n) + " is not 1");
  pose.orientation = q.normalized();
  PoseMessage m{pose, std::nullopt};
  if (b.size() == 11) {
    const double steps = b.get(10).asFloat64();
    if (!(steps >= 0 && steps < 1e18 && std::floor(steps) == steps))
      throw std::invalid_argument("steps (item 10) is not a whole number >= 0");
    m.steps = static_cast<std::uint64_t>(steps);
  }
  return m;
}

}  // namespace vtloc::viewer
