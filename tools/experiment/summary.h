#pragma once
// Statistics of a run: per filter and phase, and the JSON summary.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "trial.h"

namespace vtloc::experiment {

struct ErrorStats {
  std::size_t count = 0;
  double translation_median_mm = 0, translation_rmse_mm = 0, translation_max_mm = 0;
  double rotation_median_deg = 0, rotation_rmse_deg = 0, rotation_max_deg = 0;
  double add_s_median_mm = 0;
  double step_median_ms = 0;
};

struct FilterSummary {
  std::string name;
  ErrorStats localization;         // final visual estimate of each trial (shared by all filters)
  ErrorStats tracking;             // every tactile step of every trial
  ErrorStats tracking_vs_tracker;  // --tracker: the steps with a tracker pose, against it
};

struct RunSummary {
  Options options;
  int trials = 0;
  double localization_success_rate = 0;
  double approach_success_rate = 0;
  double median_step_ms = 0;    // every step of the main filter
  double real_time_factor = 0;  // simulated time / wall time of physics and sensors
  std::vector<FilterSummary> filters;
  // Visuo-tactile matching over the trials that had it: mean yaw of the matched correction and
  // of the exact one (deg), mean residual between the two on the contacts (mm).
  int matched_trials = 0;
  double matched_yaw_deg = 0, kinematic_yaw_deg = 0, matched_residual_mm = 0;
  // --tracker: images taken, and the tracker's poses against the simulator's truth.
  int tracker_images = 0;
  ErrorStats tracker_vs_truth;
};

RunSummary summarise(const Options& options, const std::vector<TrialRecord>& trials);
std::string format_table(const RunSummary& summary);
nlohmann::json to_json(const RunSummary& summary);

}  // namespace vtloc::experiment
