#include "scene_info.h"

#include <cstdio>
#include <numbers>

namespace vtloc::viewer {

PoseError pose_error(const geometry::Pose& estimate, const geometry::Pose& truth,
                     const geometry::SymmetryGroup& symmetries) {
  return {
      1000.0 * geometry::translation_error(estimate, truth),
      180.0 / std::numbers::pi * geometry::symmetric_rotation_error(estimate, truth, symmetries)};
}

SceneInfo scene_info(const std::optional<geometry::Pose>& estimate,
                     const std::optional<geometry::Pose>& truth,
                     const std::optional<geometry::Pose>& tracker,
                     std::optional<std::uint64_t> steps,
                     const geometry::SymmetryGroup& symmetries) {
  SceneInfo info;
  info.steps = steps;
  if (!estimate) return info;
  if (truth) info.to_truth = pose_error(*estimate, *truth, symmetries);
  if (tracker) info.to_tracker = pose_error(*estimate, *tracker, symmetries);
  return info;
}

std::vector<std::string> info_lines(const SceneInfo& info, bool have_estimate) {
  if (!have_estimate) return {"no estimate"};
  std::vector<std::string> lines;
  char line[96];
  auto add_error = [&](const char* label, const std::optional<PoseError>& e) {
    if (!e) return;
    std::snprintf(line, sizeof line, "%-22s %7.1f mm %6.1f deg", label, e->position_mm,
                  e->rotation_deg);
    lines.emplace_back(line);
  };
  add_error("estimate - truth", info.to_truth);
  add_error("estimate - tracker", info.to_tracker);
  if (info.steps) {
    std::snprintf(line, sizeof line, "filter steps %llu",
                  static_cast<unsigned long long>(*info.steps));
    lines.emplace_back(line);
  }
  if (lines.empty()) lines.emplace_back("estimate (no truth to compare)");
  return lines;
}

}  // namespace vtloc::viewer
