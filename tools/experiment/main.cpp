// vtloc-experiment: the thesis experiments (translation and rotation with the standard,
// prediction-only, vision-only and mismatch-corrected filters) in the simulated world.
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "exports.h"
#include "options.h"
#include "plots.h"
#include "summary.h"
#include "through_modules.h"
#include "trial.h"

namespace ve = vtloc::experiment;

namespace {

void write_plots(const ve::Options& options, const std::vector<ve::TrialRecord>& trials) {
  ve::OffscreenDisplay display;
  if (!display.available()) {
    std::fprintf(stderr, "vtloc-experiment: plots skipped: %s\n", display.reason().c_str());
    return;
  }
  const std::string dir = options.out + "/plots";
  const std::size_t max_lines = 10;
  // Per filter: translation and rotation error against time since tracking started, per trial.
  std::map<std::string, std::vector<ve::Series>> translation, rotation;
  for (const ve::TrialRecord& t : trials) {
    if (static_cast<std::size_t>(t.index) >= max_lines) break;
    const std::string label = "trial " + std::to_string(t.index);
    std::map<std::string, ve::Series> tt, rr;
    double start = -1.0;
    for (const ve::StepRecord& s : t.steps) {
      if (s.phase != "tactile") continue;
      if (start < 0) start = s.time;
      auto& a = tt[s.filter];
      auto& b = rr[s.filter];
      a.name = b.name = label;
      a.x.push_back(s.time - start);
      a.y.push_back(s.error.translation_mm);
      b.x.push_back(s.time - start);
      b.y.push_back(s.error.rotation_deg);
    }
    for (auto& [f, s] : tt) translation[f].push_back(s);
    for (auto& [f, s] : rr) rotation[f].push_back(s);
  }
  const std::string what = std::string(ve::to_string(options.scenario)) + ", " + options.object;
  std::vector<ve::Series> compare_t, compare_r;
  for (const auto& [f, s] : translation) {
    ve::render_line_chart(dir + "/" + f + "_translation.png", f + " UPF: " + what,
                          "time since the start of the motion (s)", "translation error (mm)", s);
    compare_t.push_back({f, s.front().x, s.front().y});
  }
  for (const auto& [f, s] : rotation) {
    ve::render_line_chart(dir + "/" + f + "_rotation.png", f + " UPF: " + what,
                          "time since the start of the motion (s)", "rotation error (deg)", s);
    compare_r.push_back({f, s.front().x, s.front().y});
  }
  if (compare_t.size() > 1) {
    ve::render_line_chart(dir + "/comparison_translation.png", "filters, trial 0: " + what,
                          "time since the start of the motion (s)", "translation error (mm)",
                          compare_t);
    ve::render_line_chart(dir + "/comparison_rotation.png", "filters, trial 0: " + what,
                          "time since the start of the motion (s)", "rotation error (deg)",
                          compare_r);
  }
}

}  // namespace

int main(int argc, char** argv) {
  ve::Options options;
  ve::ObjectModel object;
  try {
    auto parsed = ve::parse_options(argc, argv);
    if (!parsed) return 0;
    options = *parsed;
    object = ve::load_object(options.object, options.object_size);
    std::filesystem::create_directories(options.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vtloc-experiment: %s\n", e.what());
    return 2;
  }
  try {
    std::vector<ve::TrialRecord> trials;
    std::unique_ptr<ve::ModuleSession> modules;
    if (options.through_modules) modules = std::make_unique<ve::ModuleSession>(options);
    for (int k = 0; k < options.trials; ++k) {
      if (!options.quiet) {
        std::fprintf(stderr, "[trial %d/%d] seed %llu ...", k + 1, options.trials,
                     static_cast<unsigned long long>(options.seed + k));
        std::fflush(stderr);
      }
      ve::TrialRecord t =
          modules ? modules->run_trial(object, k) : ve::run_trial(options, object, k);
      char dir[32];
      std::snprintf(dir, sizeof dir, "/trial_%03d", k);
      ve::export_trial(t, options.out + dir, options.exports);
      if (!options.quiet) {
        std::fprintf(stderr,
                     " localisation %.1f mm %.1f deg (%s), approach %s, %zu steps, %.1f s "
                     "simulated in %.1f s\n",
                     t.localization_error.translation_mm, t.localization_error.rotation_deg,
                     t.localized ? "ok" : "failed", t.approached ? "ok" : t.failure.c_str(),
                     t.steps.size(), t.simulated_s, t.wall_s);
      }
      trials.push_back(std::move(t));
    }
    const ve::RunSummary summary = ve::summarise(options, trials);
    const auto json = ve::to_json(summary);
    {
      std::ofstream f(options.out + "/summary.json");
      f << json.dump(2) << '\n';
    }
    const std::string table = ve::format_table(summary);
    if (options.json) {
      std::fputs(table.c_str(), stderr);
      std::printf("%s\n", json.dump().c_str());
    } else {
      std::fputs(table.c_str(), stdout);
    }
    if (options.plots) write_plots(options, trials);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vtloc-experiment: %s\n", e.what());
    return 1;
  }
  return 0;
}
