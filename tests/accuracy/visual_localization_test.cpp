// Localisation accuracy from a visible-side cloud (occlusion, 5 mm noise, 5 % outliers) from the
// thesis prior (±0.4 m cube around the cloud centroid, Euler angles each in ±90°).
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>

#include "scenario.h"
#include "vtloc/mupf/localization_setup.h"

using namespace vtloc;

namespace {

// VTLOC_ACCURACY_ONLY="3,8" runs only those seeds (for debugging).
bool selected(int seed) {
  const char* only = std::getenv("VTLOC_ACCURACY_ONLY");
  if (!only) return true;
  std::stringstream ss(only);
  std::string item;
  while (std::getline(ss, item, ','))
    if (std::atoi(item.c_str()) == seed) return true;
  return false;
}

// Whole localisations as the tools and the localizer run them (mupf::run_localization on the
// object's model, the preset's schedule, free space from the camera).
double run_object(const std::string& spec, int seeds, mupf::Preset preset) {
  const auto object = test::load_object(spec);
  int ok = 0;
  double total_time = 0;
  int run = 0;
  for (int s = 0; s < seeds; ++s) {
    if (!selected(s)) continue;
    ++run;
    const test::Trial trial = test::make_visual_trial(*object, static_cast<std::uint64_t>(s));
    mupf::LocalizationSetup setup = mupf::localization_preset(preset);
    setup.filter.seed = 1000 + static_cast<std::uint64_t>(s);
    setup.viewpoint = test::kCamera;
    if (const char* k = std::getenv("VTLOC_ACCURACY_STEPS")) setup.schedule.steps = std::atoi(k);
    const auto t0 = std::chrono::steady_clock::now();
    const mupf::LocalizationResult r =
        mupf::run_localization(object->model, setup, trial.cloud, {}).result;
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const test::Outcome out = test::evaluate(*object, r.map, trial.truth, dt);
    total_time += dt;
    if (std::getenv("VTLOC_DEBUG_REFINE")) {
      mupf::ProximityNoise pn;
      pn.sigma = 0.005;
      pn.outlier_probability = 0.05;
      const mupf::ProximityModel pm(object->exact, trial.cloud, pn);
      std::printf("  ll(truth) %.2f ll(estimate) %.2f\n", pm.log_likelihood_at(trial.truth),
                  pm.log_likelihood_at(r.map));
    }
    const test::Outcome raw = test::evaluate(*object, r.unrefined_map, trial.truth, dt);
    ok += out.success();
    std::printf(
        "  %-10s seed %2d: %zu pts, dt %.1f mm, drot %.2f deg (unrefined %.1f mm, %.2f deg), %.2f "
        "s %s\n",
        spec.c_str(), s, trial.cloud.size(), 1000 * out.translation_error, out.rotation_error_deg,
        1000 * raw.translation_error, raw.rotation_error_deg, dt, out.success() ? "" : "FAIL");
    std::fflush(stdout);
  }
  const double rate = static_cast<double>(ok) / std::max(run, 1);
  std::printf("ACCURACY visual %s (%s): success %d/%d (%.0f %%), mean time %.2f s\n", spec.c_str(),
              mupf::to_string(preset), ok, run, 100 * rate, total_time / std::max(run, 1));
  return rate;
}

int seeds(int fallback) {
  const char* s = std::getenv("VTLOC_ACCURACY_SEEDS");
  return s ? std::atoi(s) : fallback;
}

}  // namespace

// The default (fast) schedule: at most one miss in 50 trials per object (vtloc-localize-bench
// measures 200 per object for the README).
TEST(VisualLocalization, ThesisBox) {
  EXPECT_GE(run_object("thesis_box", seeds(50), mupf::Preset::fast), 0.98);
}
TEST(VisualLocalization, Elephant) {
  EXPECT_GE(run_object("elephant", seeds(50), mupf::Preset::fast), 0.98);
}
TEST(VisualLocalization, Cow) { EXPECT_GE(run_object("cow", seeds(50), mupf::Preset::fast), 0.98); }
// The thorough preset stays as good (fewer trials: it is several times slower).
TEST(VisualLocalization, CowThorough) {
  EXPECT_GE(run_object("cow", seeds(10), mupf::Preset::thorough), 0.95);
}
