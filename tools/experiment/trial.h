#pragma once
// One trial of an experiment: the simulated world, the sensors, the hand controller and the
// filters, run through localisation, approach and the push or rotation.
#include <optional>
#include <string>
#include <vector>

#include "metrics.h"
#include "options.h"
#include "vtloc/geometry/triangle_mesh.h"
#include "vtloc/sim/types.h"

namespace vtloc::experiment {

struct StepRecord {
  std::string filter;
  int step = 0;
  double time = 0.0;  // simulated s
  std::string phase;  // "visual", "matching" or "tactile"
  geometry::Pose truth;
  geometry::Pose estimate;
  PoseError error;
  /// --tracker: the error to the ground-truth tracker's pose of the image taken at this step.
  std::optional<PoseError> error_to_tracker;
  int points = 0;
  double step_ms = 0.0;
};

struct TrialRecord {
  int index = 0;
  std::uint64_t seed = 0;
  bool localized = false;  // main filter within the success thresholds after vision
  bool approached = false;
  PoseError localization_error;
  std::string failure;  // why the trial stopped early (empty if it did not)
  std::vector<StepRecord> steps;
  std::vector<sim::PointCloud> clouds;
  std::vector<sim::Contacts> contacts;
  std::vector<sim::TimedPose> ground_truth;
  /// --tracker: images taken, and the tracker's error to the simulator's truth per pose.
  int tracker_images = 0;
  std::vector<PoseError> tracker_to_truth;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  double physics_wall_s = 0.0;  // wall time spent in the physics and sensors only
  double localization_ms = 0.0;
  /// Visuo-tactile matching (corrected filter only): yaw of the correction it found (deg, about
  /// root z), the yaw that undoes the simulated encoder offset, and the mean distance between
  /// the contacts corrected by the matched correction and by the exact inverse of the offset.
  bool matched = false;
  double matched_yaw_deg = 0.0;
  double kinematic_yaw_deg = 0.0;
  double matched_residual_mm = 0.0;
};

struct ObjectModel {
  std::string name;
  geometry::TriangleMesh mesh;
  double mass = 0.5;
  bool box_symmetric = false;
};

/// The object of --object: a preset ("box", "bottle", ...) or a mesh file.
ObjectModel load_object(const std::string& spec, double largest_side = 0.0);

/// Visual localisation succeeds when the translation error is at most 10 mm and either the
/// rotation error (modulo the object's symmetries) is at most 10 degrees or the ADD-S is at most
/// half the thesis cloud's noise (2.75 mm): a nearly round object (the bottle) may turn about its
/// axis by tens of degrees with no change the clouds could show.
inline constexpr double kSuccessTranslationMm = 10.0;
inline constexpr double kSuccessRotationDeg = 10.0;
inline constexpr double kSuccessAddSMm = 2.75;

TrialRecord run_trial(const Options& options, const ObjectModel& object, int index);

}  // namespace vtloc::experiment
