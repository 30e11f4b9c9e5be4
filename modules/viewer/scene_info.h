#pragma once
// The numbers the viewer prints in its corner and reports in `status`: the estimate's error to
// each truth it has (the simulator's ground truth, the ground-truth tracker's pose) and the
// filter's state as the estimate message carries it (its step count).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vtloc/geometry/metrics.h"
#include "vtloc/geometry/pose.h"

namespace vtloc::viewer {

struct PoseError {
  double position_mm = 0.0;
  double rotation_deg = 0.0;  // the smallest over the object's symmetries
};

struct SceneInfo {
  std::optional<PoseError> to_truth;
  std::optional<PoseError> to_tracker;
  std::optional<std::uint64_t> steps;
};

/// The error of `estimate` to `truth`, rotations compared modulo `symmetries`.
PoseError pose_error(const geometry::Pose& estimate, const geometry::Pose& truth,
                     const geometry::SymmetryGroup& symmetries);

/// The info of a scene's estimate; errors only where both poses are known.
SceneInfo scene_info(const std::optional<geometry::Pose>& estimate,
                     const std::optional<geometry::Pose>& truth,
                     const std::optional<geometry::Pose>& tracker,
                     std::optional<std::uint64_t> steps, const geometry::SymmetryGroup& symmetries);

/// The corner's lines, e.g. "estimate - truth     12.3 mm   4.5 deg".
std::vector<std::string> info_lines(const SceneInfo& info, bool have_estimate);

}  // namespace vtloc::viewer
