#include "vtloc/control/workspace.h"

#include <cstdio>

namespace vtloc::control {

namespace {
std::string text(const geometry::Vector3& p) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.3f %.3f %.3f)", p.x(), p.y(), p.z());
  return b;
}
}  // namespace

bool Workspace::contains(const geometry::Vector3& p) const {
  return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
}

std::optional<std::string> Workspace::refusal(const geometry::Vector3& from,
                                              const geometry::Vector3& displacement) const {
  const std::string bounds = "the workspace " + text(min) + " .. " + text(max);
  if (!contains(from))
    return "the object is at " + text(from) + ", outside " + bounds +
           " (move it back, or reset the simulator)";
  const geometry::Vector3 to = from + displacement;
  if (!contains(to))
    return "it would take the object to " + text(to) + ", outside " + bounds +
           " (move it back, or reset the simulator)";
  return std::nullopt;
}

}  // namespace vtloc::control
