// Tactile tracking of a static box from three contacts on one face (a case where most of the
// state is unobservable): with particles treated as point samples (carry_covariance = false)
// the weights stay informative and the estimate does not random-walk away from the truth.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "brute_force_backend.h"
#include "vtloc/geometry/primitives.h"
#include "vtloc/mupf/point_filter.h"

using namespace vtloc;

namespace {

struct TrackingOutcome {
  double final_translation_error = 0;  // m, of the MAP estimate after the last step
  double final_normal_error = 0;       // m, its component along the touched face's normal
  double mean_ess_fraction = 0;        // mean over steps of N_eff / N
};

TrackingOutcome track_static_box(bool carry_covariance) {
  const auto mesh = geometry::make_box(0.24, 0.17, 0.055);
  auto backend = std::make_shared<test::BruteForceBackend>(mesh);
  const geometry::Pose truth = geometry::Pose::from_euler_zyx({-0.4, 0.0, -0.0725}, 2.17, 0, 0);
  std::vector<geometry::Vector3> contacts;
  for (double x : {-0.035, 0.0, 0.035}) contacts.push_back(truth.transform({x, 0.085, 0.0045}));

  mupf::FilterConfig config;
  config.particles = 100;
  config.seed = 3;
  config.carry_covariance = carry_covariance;
  mupf::PointFilter filter(config, backend);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  mupf::ParticleSet particles(config.particles);
  for (auto& p : particles) {
    geometry::Vector6 d;
    for (int k = 0; k < 3; ++k) d[k] = 0.002 * normal(rng);
    for (int k = 3; k < 6; ++k) d[k] = (std::numbers::pi / 180.0) * normal(rng);
    p.state = truth.oplus(d);
  }
  filter.initialise(std::move(particles));

  mupf::PointStep step;
  step.points = contacts;
  step.modality = mupf::Modality::tactile;
  step.input.dt = 0.01;
  TrackingOutcome out;
  const int steps = 400;
  for (int k = 0; k < steps; ++k)
    out.mean_ess_fraction += filter.step(step).effective_sample_size / config.particles / steps;
  const geometry::Vector3 error = filter.map_estimate().position - truth.position;
  out.final_translation_error = error.norm();
  out.final_normal_error = std::abs(error.dot(truth.rotation() * geometry::Vector3::UnitY()));
  return out;
}

}  // namespace

TEST(TactileTracking, StaticBoxFromOneFaceDoesNotDriftWithPointSampleProposals) {
  const TrackingOutcome o = track_static_box(false);
  const TrackingOutcome carried = track_static_box(true);  // van der Merwe's form, for the record
  std::printf("point-sample proposals: final error %.1f mm (normal %.2f mm), mean ESS %.2f N\n",
              1e3 * o.final_translation_error, 1e3 * o.final_normal_error, o.mean_ess_fraction);
  std::printf("carried covariances:    final error %.1f mm (normal %.2f mm), mean ESS %.2f N\n",
              1e3 * carried.final_translation_error, 1e3 * carried.final_normal_error,
              carried.mean_ess_fraction);
  // The contacts pin the touched face: along its normal the estimate must stay within a few
  // contact-noise σ (3 mm) / sqrt(3 points). Along the face the state is unobservable and the
  // transition prior alone allows a random walk of sqrt(Q·t) = sqrt(1e-5 · 4) ≈ 6.3 mm per axis
  // over the 4 s: allow 3σ of it in the two tangential axes.
  EXPECT_LT(o.final_normal_error, 0.002);
  EXPECT_LT(o.final_translation_error, 3.0 * std::sqrt(2.0 * 1e-5 * 4.0));
  // Weights stay informative instead of collapsing to one particle at every step.
  EXPECT_GT(o.mean_ess_fraction, 0.2);
}
