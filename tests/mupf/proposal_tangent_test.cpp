// The proposal is drawn in the prior's tangent space, x = x⁻ ⊕ (dx + Lε), so the transition and
// the proposal densities share one parameterisation. On a model that is exactly linear-Gaussian in
// that tangent space (x⁻ at the identity rotation, y = H·[t; log R] + v), every particle drawn
// from one predecessor then has the same weight p(y | x_prev): the spread of the log-weights is
// zero up to rounding, whatever the size of the rotation correction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "vtloc/mupf/linear_gaussian_model.h"
#include "vtloc/mupf/unscented_particle_filter.h"

using namespace vtloc;

namespace {

/// Max − min of the log-weights after one step whose measurement corrects the rotation by about
/// `rotation_correction` rad (about each axis).
double log_weight_spread(double rotation_correction) {
  mupf::FilterConfig cfg;
  cfg.particles = 200;
  cfg.seed = 5;
  cfg.process_noise << 1e-4, 1e-4, 1e-4, 1e-2, 1e-2, 1e-2;  // per second, dt = 1
  cfg.carry_covariance = false;                             // P⁻ = QΔt: the optimal proposal
  cfg.resample_threshold = 0.0;
  cfg.robust_update_scale = 0.0;
  cfg.compute_map = false;
  mupf::UnscentedParticleFilter filter(cfg);
  mupf::ParticleSet set(static_cast<std::size_t>(cfg.particles));
  for (auto& p : set) {
    p.state.position = geometry::Vector3(0.1, -0.05, 0.2);  // identity rotation
    p.covariance = 1e-12 * geometry::Matrix6::Identity();
  }
  filter.initialise(set);
  const double r = 1e-2;  // measurement variance: the Kalman gain on the rotation is 1/2
  Eigen::MatrixXd h = Eigen::MatrixXd::Identity(6, 6);
  Eigen::VectorXd y(6);
  y << 0.101, -0.049, 0.2, 2.0 * rotation_correction, -2.0 * rotation_correction,
      2.0 * rotation_correction;
  const mupf::LinearGaussianModel model(h, y, r);
  const mupf::MeasurementModel* models[] = {&model};
  mupf::MotionInput u;
  u.dt = 1.0;
  filter.step(&model, models, u);
  double lo = 1e300, hi = -1e300;
  for (const auto& p : filter.particles()) {
    lo = std::min(lo, p.log_weight);
    hi = std::max(hi, p.log_weight);
  }
  return hi - lo;
}

}  // namespace

TEST(ProposalTangentSpace, OptimalProposalGivesEqualWeightsOnALinearGaussianModel) {
  for (double c : {0.006, 0.02, 0.05}) {
    const double spread = log_weight_spread(c);
    std::printf("rotation corrected by %.3f rad: log-weight spread %.3g nats\n", c, spread);
    EXPECT_LT(spread, 1e-6) << "rotation correction " << c;
  }
}
