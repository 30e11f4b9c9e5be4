// The per-particle UKF correction: equals the Kalman filter on a linear-Gaussian model, and the
// push-through form equals the dense 3m × 3m form on the proximity model.
#include "vtloc/mupf/ukf_update.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "brute_force_backend.h"
#include "vtloc/geometry/primitives.h"
#include "vtloc/mupf/linear_gaussian_model.h"
#include "vtloc/mupf/proximity_model.h"

using namespace vtloc;

namespace {

geometry::Matrix6 random_spd6(std::mt19937& g, double scale) {
  std::normal_distribution<double> d;
  geometry::Matrix6 a;
  for (int i = 0; i < 36; ++i) a.data()[i] = d(g);
  return scale * (a * a.transpose() + 0.5 * geometry::Matrix6::Identity());
}

}  // namespace

TEST(UkfUpdate, EqualsKalmanFilterOnLinearGaussianModel) {
  std::mt19937 g(11);
  std::normal_distribution<double> d;
  // Prior mean with identity rotation: h(x⁻ ⊕ δ) = H (s⁻ + δ) exactly, so the UT is exact and
  // the UKF must reproduce the Kalman update to rounding.
  mupf::PoseGaussian prior;
  prior.mean.position = geometry::Vector3(0.1, -0.2, 0.3);
  prior.covariance = random_spd6(g, 1e-3);
  const int k = 9;
  Eigen::MatrixXd h(k, 6);
  for (int i = 0; i < h.size(); ++i) h.data()[i] = d(g);
  Eigen::VectorXd y(k);
  for (int i = 0; i < k; ++i) y[i] = d(g) * 0.1;
  const double r = 2e-3;
  const mupf::LinearGaussianModel model(h, y, r);
  for (const mupf::UnscentedParameters p :
       {mupf::UnscentedParameters{1.0, 2.0, 0.0}, {0.5, 2.0, 0.0}}) {
    const mupf::UnscentedTransform ut(6, p);
    mupf::UkfWorkspace ws;
    const mupf::PoseGaussian post = mupf::ukf_correct(prior, model, ut, ws);
    // Kalman filter in tangent coordinates.
    const geometry::Vector6 s = mupf::tangent_coordinates(prior.mean);
    const Eigen::MatrixXd pyy =
        h * prior.covariance * h.transpose() + r * Eigen::MatrixXd::Identity(k, k);
    const Eigen::MatrixXd kg = prior.covariance * h.transpose() * pyy.inverse();
    const geometry::Vector6 dx = kg * (y - h * s);
    const geometry::Matrix6 pk = prior.covariance - kg * pyy * kg.transpose();
    EXPECT_LT((post.mean.ominus(prior.mean) - dx).norm(), 1e-9);
    EXPECT_LT((post.covariance - pk).norm(), 1e-12);
  }
}

TEST(UkfUpdate, PushThroughEqualsDenseOnProximityModel) {
  std::mt19937 g(21);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  auto backend = std::make_shared<test::BruteForceBackend>(geometry::make_box(0.24, 0.17, 0.055));
  for (double robust : {0.0, 1.5}) {
    std::vector<geometry::Vector3> pts;
    for (int i = 0; i < 40; ++i) pts.emplace_back(u(g), u(g), 0.5 * u(g));
    mupf::ProximityNoise noise;
    noise.sigma = 0.01;
    noise.robust_update_scale = robust;  // robust: per-point variances differ (diagonal V)
    const mupf::ProximityModel model(backend, pts, noise);
    mupf::PoseGaussian prior;
    prior.mean =
        geometry::Pose::from_euler_zyx(geometry::Vector3(0.01, 0.02, -0.01), 0.3, -0.2, 0.1);
    prior.covariance = random_spd6(g, 1e-4);
    for (const mupf::UnscentedParameters p :
         {mupf::UnscentedParameters{1.0, 2.0, 0.0}, {0.3, 2.0, 0.0}}) {
      const mupf::UnscentedTransform ut(6, p);
      mupf::UkfWorkspace ws;
      const auto a = mupf::ukf_correct(prior, model, ut, ws, mupf::UkfSolver::push_through, 1e-300);
      const auto b = mupf::ukf_correct(prior, model, ut, ws, mupf::UkfSolver::dense, 1e-300);
      EXPECT_LT(a.mean.ominus(b.mean).norm(), 1e-9);
      EXPECT_LT((a.covariance - b.covariance).norm(), 1e-9);
      EXPECT_GT(a.mean.ominus(prior.mean).norm(), 1e-4);  // the update did something
    }
  }
}
