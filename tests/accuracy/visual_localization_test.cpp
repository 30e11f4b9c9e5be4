// Localisation accuracy from a visible-side cloud (occlusion, 5 mm noise, 5 % outliers) from the
// thesis prior (±0.4 m cube around the cloud centroid, Euler angles each in ±90°).
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>

#include "scenario.h"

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

double run_object(const std::string& spec, int seeds, int particles) {
  const auto object = test::load_object(spec);
  int ok = 0;
  double total_time = 0;
  for (int s = 0; s < seeds; ++s) {
    if (!selected(s)) continue;
    const test::Trial trial = test::make_visual_trial(*object, static_cast<std::uint64_t>(s));
    mupf::FilterConfig cfg;
    cfg.particles = particles;
    cfg.seed = 1000 + static_cast<std::uint64_t>(s);
    geometry::Vector3 centroid = geometry::Vector3::Zero();
    for (const auto& p : trial.cloud) centroid += p;
    cfg.prior.center = centroid / static_cast<double>(trial.cloud.size());
    const auto t0 = std::chrono::steady_clock::now();
    const mupf::LocalizationResult r =
        mupf::localize(cfg, object->grid, trial.cloud, {}, test::visual_options(*object));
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
  const double rate = static_cast<double>(ok) / seeds;
  std::printf("ACCURACY visual %s: success %d/%d (%.0f %%), mean time %.2f s, N = %d\n",
              spec.c_str(), ok, seeds, 100 * rate, total_time / seeds, particles);
  return rate;
}

int seeds() {
  const char* s = std::getenv("VTLOC_ACCURACY_SEEDS");
  return s ? std::atoi(s) : 20;
}

}  // namespace

TEST(VisualLocalization, ThesisBox) { EXPECT_GE(run_object("thesis_box", seeds(), 300), 0.95); }
TEST(VisualLocalization, Elephant) { EXPECT_GE(run_object("elephant", seeds(), 300), 0.95); }
TEST(VisualLocalization, Cow) { EXPECT_GE(run_object("cow", seeds(), 300), 0.95); }
