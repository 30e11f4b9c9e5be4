// The localizer's rotation hypotheses: a deliberately weak filter (one particle, one step) ends
// in whatever basin its prior draw falls into; turning the estimate about its axes and refining
// must recover the true pose (up to the box's symmetries) much more often than without.
#include <gtest/gtest.h>

#include <memory>
#include <numbers>

#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/metrics.h"
#include "vtloc/geometry/primitives.h"
#include "vtloc/geometry/sampling.h"
#include "vtloc/mupf/localizer.h"

using namespace vtloc;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

int successes(int hypotheses, int seeds) {
  const auto mesh = geometry::make_box(0.24, 0.17, 0.055);
  auto backend = std::make_shared<geometry::ExactBackend>(mesh);
  const geometry::Pose truth = geometry::Pose::from_euler_zyx({-0.4, 0.05, -0.08}, 0.4, 0, 0);
  std::vector<geometry::Vector3> cloud;
  for (const auto& s : geometry::sample_surface(mesh, 100, 7))
    cloud.push_back(truth.transform(s.point));
  int ok = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    mupf::FilterConfig cfg;
    cfg.particles = 1;
    cfg.seed = static_cast<std::uint64_t>(seed);
    cfg.visual.outlier_probability = 0.0;
    cfg.prior.center = truth.position;
    cfg.prior.radius = 0.02;
    mupf::LocalizerOptions opt;
    opt.steps = 1;
    opt.rotation_hypotheses = hypotheses;
    const auto r = mupf::localize(cfg, backend, cloud, {}, opt);
    const double err = geometry::symmetric_rotation_error(r.map, truth, geometry::box_symmetries());
    if (err < 2 * kDeg && geometry::translation_error(r.map, truth) < 0.003) ++ok;
  }
  return ok;
}

}  // namespace

TEST(LocalizerHypotheses, RecoverPosesThatOneParticleMisses) {
  const int seeds = 12;
  const int without = successes(0, seeds);
  const int with = successes(12, seeds);
  std::printf("one particle, one step: %d/%d without hypotheses, %d/%d with\n", without, seeds,
              with, seeds);
  // Measured: 6/12 without, 12/12 with.
  EXPECT_GE(with, 11);
  EXPECT_GE(with, without + 4);
}
