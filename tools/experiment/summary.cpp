#include "summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "vtloc/geometry/statistics.h"

namespace vtloc::experiment {

namespace {

using geometry::median;
using geometry::rmse;

double maximum(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

ErrorStats stats(const std::vector<PoseError>& errors, const std::vector<double>& ms) {
  ErrorStats s;
  s.count = errors.size();
  std::vector<double> t, r, a;
  for (const PoseError& e : errors) {
    t.push_back(e.translation_mm);
    r.push_back(e.rotation_deg);
    a.push_back(e.add_s_mm);
  }
  s.translation_median_mm = median(t);
  s.translation_rmse_mm = rmse(t);
  s.translation_max_mm = maximum(t);
  s.rotation_median_deg = median(r);
  s.rotation_rmse_deg = rmse(r);
  s.rotation_max_deg = maximum(r);
  s.add_s_median_mm = median(a);
  s.step_median_ms = median(ms);
  return s;
}

ErrorStats stats(const std::vector<const StepRecord*>& steps) {
  std::vector<PoseError> errors;
  std::vector<double> ms;
  for (const StepRecord* p : steps) {
    errors.push_back(p->error);
    ms.push_back(p->step_ms);
  }
  return stats(errors, ms);
}

nlohmann::json stats_json(const ErrorStats& s) {
  return {{"steps", s.count},
          {"translation_median_mm", s.translation_median_mm},
          {"translation_rmse_mm", s.translation_rmse_mm},
          {"translation_max_mm", s.translation_max_mm},
          {"rotation_median_deg", s.rotation_median_deg},
          {"rotation_rmse_deg", s.rotation_rmse_deg},
          {"rotation_max_deg", s.rotation_max_deg},
          {"add_s_median_mm", s.add_s_median_mm},
          {"median_step_ms", s.step_median_ms}};
}

}  // namespace

RunSummary summarise(const Options& options, const std::vector<TrialRecord>& trials) {
  RunSummary r;
  r.options = options;
  r.trials = static_cast<int>(trials.size());
  const std::string main = to_string(options.filters.front());
  std::vector<const StepRecord*> main_steps, last_visual;
  std::vector<PoseError> tracker_errors;
  double simulated = 0.0, physics = 0.0;
  int localized = 0, approached = 0;
  for (const TrialRecord& t : trials) {
    localized += t.localized;
    approached += t.approached;
    simulated += t.simulated_s;
    physics += t.physics_wall_s;
    const StepRecord* last = nullptr;
    for (const StepRecord& s : t.steps) {
      if (s.filter == main) main_steps.push_back(&s);
      if (s.phase == "visual") last = &s;
    }
    if (last) last_visual.push_back(last);
    r.tracker_images += t.tracker_images;
    tracker_errors.insert(tracker_errors.end(), t.tracker_to_truth.begin(),
                          t.tracker_to_truth.end());
    if (t.matched) {
      ++r.matched_trials;
      r.matched_yaw_deg += t.matched_yaw_deg;
      r.kinematic_yaw_deg += t.kinematic_yaw_deg;
      r.matched_residual_mm += t.matched_residual_mm;
    }
  }
  if (r.matched_trials > 0) {
    r.matched_yaw_deg /= r.matched_trials;
    r.kinematic_yaw_deg /= r.matched_trials;
    r.matched_residual_mm /= r.matched_trials;
  }
  if (!trials.empty()) {
    r.localization_success_rate = static_cast<double>(localized) / trials.size();
    r.approach_success_rate = static_cast<double>(approached) / trials.size();
  }
  r.real_time_factor = physics > 0 ? simulated / physics : 0.0;
  r.tracker_vs_truth = stats(tracker_errors, {});
  std::vector<double> ms;
  for (const StepRecord* s : main_steps) ms.push_back(s->step_ms);
  r.median_step_ms = median(ms);
  const ErrorStats localization = stats(last_visual);
  for (FilterKind k : options.filters) {
    FilterSummary f;
    f.name = to_string(k);
    f.localization = localization;
    std::vector<const StepRecord*> tactile;
    for (const TrialRecord& t : trials) {
      for (const StepRecord& s : t.steps) {
        if (s.filter == f.name && s.phase == "tactile") tactile.push_back(&s);
      }
    }
    f.tracking = stats(tactile);
    std::vector<PoseError> to_tracker;
    std::vector<double> ms_to_tracker;
    for (const StepRecord* p : tactile) {
      if (!p->error_to_tracker) continue;
      to_tracker.push_back(*p->error_to_tracker);
      ms_to_tracker.push_back(p->step_ms);
    }
    f.tracking_vs_tracker = stats(to_tracker, ms_to_tracker);
    r.filters.push_back(f);
  }
  return r;
}

std::string format_table(const RunSummary& s) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line,
                "scenario %s, object %s, world %s (input %s, %s clouds), mismatch %.1f deg, %d "
                "trials (seed %llu): localisation success %.0f %%, approach success %.0f %%, "
                "median step %.2f ms, physics real-time factor %.1f\n",
                to_string(s.options.scenario), s.options.object.c_str(),
                s.options.world_name.c_str(), s.options.measured_input ? "measured" : "commanded",
                s.options.depth_camera ? "camera" : "thesis", s.options.mismatch_deg, s.trials,
                static_cast<unsigned long long>(s.options.seed), 100 * s.localization_success_rate,
                100 * s.approach_success_rate, s.median_step_ms, s.real_time_factor);
  out += line;
  std::snprintf(line, sizeof line, "%-16s %-13s %6s | %8s %8s %8s | %8s %8s %8s | %8s %8s\n",
                "filter", "phase", "steps", "t_med_mm", "t_rms_mm", "t_max_mm", "r_med_deg",
                "r_rms_deg", "r_max_deg", "ADDS_mm", "step_ms");
  out += line;
  auto row = [&](const std::string& name, const char* phase, const ErrorStats& e) {
    std::snprintf(line, sizeof line,
                  "%-16s %-13s %6zu | %8.2f %8.2f %8.2f | %8.2f %8.2f %8.2f | %8.2f %8.3f\n",
                  name.c_str(), phase, e.count, e.translation_median_mm, e.translation_rmse_mm,
                  e.translation_max_mm, e.rotation_median_deg, e.rotation_rmse_deg,
                  e.rotation_max_deg, e.add_s_median_mm, e.step_median_ms);
    out += line;
  };
  if (s.matched_trials > 0) {
    char residual[64] = "not measured (through the daemons)";
    if (!std::isnan(s.matched_residual_mm))
      std::snprintf(residual, sizeof residual, "%.2f mm", s.matched_residual_mm);
    std::snprintf(line, sizeof line,
                  "visuo-tactile matching (%d trials): correction yaw %.2f deg (exact %.2f deg), "
                  "mean residual on the contacts %s\n",
                  s.matched_trials, s.matched_yaw_deg, s.kinematic_yaw_deg, residual);
    out += line;
  }
  if (!s.filters.empty()) row("(shared)", "localisation", s.filters.front().localization);
  for (const FilterSummary& f : s.filters) row(f.name, "tracking", f.tracking);
  if (s.options.tracker) {
    std::snprintf(line, sizeof line,
                  "against the ground-truth tracker (%zu poses of %d images; the tracker against "
                  "the simulator's truth: t_rms %.2f mm, r_rms %.3f deg):\n",
                  s.tracker_vs_truth.count, s.tracker_images,
                  s.tracker_vs_truth.translation_rmse_mm, s.tracker_vs_truth.rotation_rmse_deg);
    out += line;
    for (const FilterSummary& f : s.filters) row(f.name, "vs tracker", f.tracking_vs_tracker);
  }
  return out;
}

nlohmann::json to_json(const RunSummary& s) {
  nlohmann::json j;
  j["trials"] = s.trials;
  j["localization_success_rate"] = s.localization_success_rate;
  j["median_step_ms"] = s.median_step_ms;
  const ErrorStats& main = s.filters.front().tracking;
  j["tracking"] = {{"translation_rmse_mm", main.translation_rmse_mm},
                   {"rotation_rmse_deg", main.rotation_rmse_deg},
                   {"translation_max_mm", main.translation_max_mm},
                   {"rotation_max_deg", main.rotation_max_deg},
                   {"translation_median_mm", main.translation_median_mm},
                   {"rotation_median_deg", main.rotation_median_deg},
                   {"add_s_median_mm", main.add_s_median_mm},
                   {"steps", main.count}};
  j["scenario"] = to_string(s.options.scenario);
  j["object"] = s.options.object;
  j["mismatch_deg"] = s.options.mismatch_deg;
  j["world"] = s.options.world_name;
  j["input"] = s.options.measured_input ? "measured" : "commanded";
  j["cloud"] = s.options.depth_camera ? "camera" : "thesis";
  j["world_errors"] = nlohmann::json::object();
  for (const auto& k : sim::world_error_keys())
    j["world_errors"][k.name] = sim::get_world_error(s.options.world, k.name);
  j["seed"] = s.options.seed;
  j["particles"] = s.options.particles;
  j["approach_success_rate"] = s.approach_success_rate;
  j["physics_real_time_factor"] = s.real_time_factor;
  j["localization"] = stats_json(s.filters.front().localization);
  if (s.matched_trials > 0) {
    j["matching"] = {{"trials", s.matched_trials},
                     {"correction_yaw_deg", s.matched_yaw_deg},
                     {"exact_yaw_deg", s.kinematic_yaw_deg},
                     {"residual_mm", s.matched_residual_mm}};
  }
  j["filters"] = nlohmann::json::object();
  for (const FilterSummary& f : s.filters) {
    j["filters"][f.name] = stats_json(f.tracking);
    if (s.options.tracker) j["filters"][f.name]["vs_tracker"] = stats_json(f.tracking_vs_tracker);
  }
  if (s.options.tracker) {
    j["tracker"] = stats_json(s.tracker_vs_truth);
    j["tracker"]["images"] = s.tracker_images;
  }
  return j;
}

}  // namespace vtloc::experiment
