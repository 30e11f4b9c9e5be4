#pragma once
// Where the object may be taken: the table's top, in the root frame, less a margin for the
// object's size. A phase whose planned motion would take the estimated object outside is
// refused before the hand moves (repeated pushes would otherwise drag it off the table).
#include <optional>
#include <string>

#include "vtloc/geometry/pose.h"

namespace vtloc::control {

struct Workspace {
  /// The thesis table (world x -0.05..0.95, y -0.4..0.4, root at (0, 0, 0.6) yaw pi: root x
  /// -0.95..0.05, y -0.4..0.4, top at root z -0.10) less 10 cm, and 10 cm of height above it.
  geometry::Vector3 min{-0.85, -0.30, -0.15};
  geometry::Vector3 max{-0.05, 0.30, 0.10};

  bool contains(const geometry::Vector3& p) const;
  /// Why moving the object's centre from `from` by `displacement` leaves the workspace (the box
  /// is convex: the end point decides); nullopt when it stays inside.
  std::optional<std::string> refusal(const geometry::Vector3& from,
                                     const geometry::Vector3& displacement) const;
};

}  // namespace vtloc::control
