#pragma once
// What the viewer knows of the world at one moment: the newest message of each input, and the
// corner's text made from them. A plain value, copied to the render thread.
#include <optional>
#include <string>
#include <vector>

#include "hand_message.h"
#include "vtloc/geometry/pose.h"

namespace vtloc::viewer {

struct Scene {
  std::optional<geometry::Pose> estimate;
  std::optional<geometry::Pose> truth;    // truth:i (the simulator's ground truth)
  std::optional<geometry::Pose> tracker;  // tracker:i (the ground-truth tracker's pose)
  std::optional<std::uint64_t> steps;     // the estimate's filter steps, when it carries them
  std::vector<geometry::Vector3> cloud;
  std::vector<geometry::Vector3> contacts;
  std::optional<HandDrawing> hand;  // hand:i
  std::vector<std::string> info;    // the corner's lines (scene_info.h)
};

}  // namespace vtloc::viewer
