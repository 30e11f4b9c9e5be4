// The UPF's weighted posterior against the closed-form Kalman posterior on a linear-Gaussian
// model (rotations kept small so that the pose manifold is flat to well below the tolerance).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "vtloc/mupf/estimates.h"
#include "vtloc/mupf/linear_gaussian_model.h"
#include "vtloc/mupf/matrix_sqrt.h"
#include "vtloc/mupf/random.h"
#include "vtloc/mupf/unscented_particle_filter.h"

using namespace vtloc;

namespace {

struct Moments {
  geometry::Vector6 mean;
  geometry::Matrix6 cov;
};

Moments particle_moments(const mupf::UnscentedParticleFilter& f) {
  const auto w = f.weights();
  Moments m{geometry::Vector6::Zero(), geometry::Matrix6::Zero()};
  for (std::size_t i = 0; i < w.size(); ++i)
    m.mean += w[i] * mupf::tangent_coordinates(f.particles()[i].state);
  for (std::size_t i = 0; i < w.size(); ++i) {
    const geometry::Vector6 d = mupf::tangent_coordinates(f.particles()[i].state) - m.mean;
    m.cov += w[i] * d * d.transpose();
  }
  return m;
}

/// One filter run against the Kalman filter. `carried`: every particle carries the prior
/// covariance P0, so its UKF proposal starts from P0 + Q (far wider than the optimal proposal from
/// Q): the weights must then correct for a proposal that is not the target. `neff_floor[k]` is a
/// fixed fraction of N that N_eff must exceed at step k (about half of what a correct filter
/// gives); the Monte Carlo tolerances are derived from that floor, not from the N_eff the filter
/// reports (a broken weight that collapses N_eff must not widen its own tolerance).
void run_case(std::uint64_t seed, bool resample, bool carried,
              const std::array<double, 3>& neff_floor) {
  geometry::Vector6 s0;
  s0 << 0.10, -0.05, 0.20, 0.004, -0.003, 0.002;
  geometry::Vector6 p0d;
  p0d << 4e-4, 2e-4, 3e-4, 1e-4, 1.5e-4, 0.8e-4;
  const geometry::Matrix6 p0 = p0d.asDiagonal();
  geometry::Vector6 qd;
  qd << 1e-4, 1e-4, 5e-5, 5e-5, 5e-5, 5e-5;
  const geometry::Matrix6 q = qd.asDiagonal();

  mupf::FilterConfig cfg;
  // Fewer particles under the sanitizers (10-50x slower); the tolerances follow N_eff.
#if defined(__SANITIZE_ADDRESS__)
  cfg.particles = 4000;
#else
  cfg.particles = 20000;
#endif
  cfg.seed = seed;
  cfg.process_noise = qd;  // per second, dt = 1
  cfg.resample_threshold = resample ? 0.5 : 0.0;
  cfg.robust_update_scale = 0.0;
  cfg.compute_map = false;  // O(N²) for 20000 particles; the MAP has its own test
  mupf::UnscentedParticleFilter filter(cfg);
  // Prior particles: exact draws from N(s0, P0) in tangent coordinates at the identity.
  mupf::ParticleSet set(static_cast<std::size_t>(cfg.particles));
  const geometry::Matrix6 l0 = p0.llt().matrixL();
  for (std::size_t i = 0; i < set.size(); ++i) {
    mupf::Rng rng(mupf::stream_seed(seed + 1000, 0, i));
    const geometry::Vector6 s = s0 + l0 * rng.normal6();
    set[i].state.position = s.head<3>();
    set[i].state.orientation = geometry::exp_so3(s.tail<3>());
    // The particles are exact point draws of the prior, so their own covariance is (almost) zero:
    // P⁻ = QΔt and the UKF proposal is then the optimal proposal p(x_k | x_{k-1}, y_k).
    set[i].covariance = carried ? p0 : geometry::Matrix6(1e-12 * geometry::Matrix6::Identity());
    set[i].log_weight = 0.0;
  }
  filter.initialise(set);

  std::mt19937 g(static_cast<unsigned>(seed));
  std::normal_distribution<double> d;
  // A true state drawn from the prior, measured with the model's noise (a consistent data set).
  geometry::Vector6 truth = s0;
  for (int i = 0; i < 6; ++i) truth[i] += std::sqrt(p0d[i]) * d(g);
  geometry::Vector6 m = s0;
  geometry::Matrix6 p = p0;
  for (int k = 0; k < 3; ++k) {
    const int dim = 4 + k;
    Eigen::MatrixXd h(dim, 6);
    for (int i = 0; i < h.size(); ++i) h.data()[i] = d(g);
    const double r = 3e-4;
    Eigen::VectorXd y(dim);
    y = h * truth;
    for (int i = 0; i < dim; ++i) y[i] += std::sqrt(r) * d(g);
    const mupf::LinearGaussianModel model(h, y, r);
    const mupf::MeasurementModel* models[] = {&model};
    mupf::MotionInput u;
    u.dt = 1.0;
    const mupf::StepResult res = filter.step(&model, models, u);
    const double neff = neff_floor[static_cast<std::size_t>(k)] * cfg.particles;
    EXPECT_GT(res.effective_sample_size, neff) << "step " << k << " seed " << seed;
    // Monte Carlo tolerances from the N_eff floor: E‖mean error‖²_P⁻¹ ≈ 6/N_eff and the whitened
    // covariance entries have standard deviation about √(2/N_eff).
    // Kalman filter for x_k = x_{k−1} + w, y = H x + v.
    const geometry::Matrix6 pp = p + q;
    const Eigen::MatrixXd s = h * pp * h.transpose() + r * Eigen::MatrixXd::Identity(dim, dim);
    const Eigen::MatrixXd kg = pp * h.transpose() * s.inverse();
    m = m + kg * (y - h * m);
    p = pp - kg * s * kg.transpose();

    const Moments est = particle_moments(filter);
    const double mahal = std::sqrt((est.mean - m).dot(p.inverse() * (est.mean - m)));
    EXPECT_LT(mahal, 3.0 * std::sqrt(6.0 / neff)) << "step " << k << " seed " << seed;
    // Covariance: compare in the whitened frame, every entry of L⁻¹ P̂ L⁻ᵀ − I.
    const geometry::Matrix6 lk = p.llt().matrixL();
    const geometry::Matrix6 li = lk.inverse();
    const geometry::Matrix6 white = li * est.cov * li.transpose() - geometry::Matrix6::Identity();
    std::printf("step %d N_eff %.0f (floor %.0f) mean error %.3f (Mahalanobis) cov error %.3f\n", k,
                res.effective_sample_size, neff, mahal, white.cwiseAbs().maxCoeff());
    EXPECT_LT(white.cwiseAbs().maxCoeff(), 4.0 * std::sqrt(2.0 / neff))
        << "step " << k << " seed " << seed << "\n"
        << white;
  }
}

}  // namespace

// Without resampling N_eff decays from step to step (the weights keep every step's spread).
TEST(UpfLinearGaussian, PosteriorMatchesKalmanWithoutResampling) {
  run_case(7, false, false, {0.1, 0.0075, 0.004});
}
TEST(UpfLinearGaussian, PosteriorMatchesKalmanWithResampling) {
  run_case(8, true, false, {0.03, 0.03, 0.03});
}
// A proposal that is not the optimal one (each particle's UKF starts from P0 + Q).
TEST(UpfLinearGaussian, PosteriorMatchesKalmanWithCarriedCovariances) {
  run_case(10, true, true, {0.025, 0.025, 0.025});
}
