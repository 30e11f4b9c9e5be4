// The per-particle UKF correction: equals the Kalman filter on a linear-Gaussian model, and the
// push-through form equals the dense 3m × 3m form on the proximity model.
#include "vtloc/mupf/ukf_update.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "brute_force_backend.h"
#include "vtloc/geometry/primitives.h"
#include "vtloc/geometry/simd.h"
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

namespace {

// Every SIMD level available here; row counts 3m that are and are not multiples of the kernel's
// four-row quads and 64-row blocks.
std::vector<geometry::SimdLevel> levels() {
  std::vector<geometry::SimdLevel> out;
  for (geometry::SimdLevel l :
       {geometry::SimdLevel::portable, geometry::SimdLevel::sse2, geometry::SimdLevel::avx2})
    if (geometry::simd_level_available(l)) out.push_back(l);
  return out;
}

struct ProximityCase {
  std::vector<geometry::Vector3> points;
  mupf::ProximityNoise noise;
  mupf::PoseGaussian prior;
};

std::vector<ProximityCase> proximity_cases(std::mt19937& g) {
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  std::vector<ProximityCase> cases;
  for (int m : {1, 23, 40, 101}) {
    for (double robust : {0.0, 1.5}) {
      ProximityCase c;
      for (int i = 0; i < m; ++i) c.points.emplace_back(u(g), u(g), 0.5 * u(g));
      c.noise.sigma = 0.01;
      c.noise.robust_update_scale = robust;  // robust: per-point variances differ (diagonal V)
      c.prior.mean = geometry::Pose::from_euler_zyx(geometry::Vector3(u(g), u(g), u(g)) * 0.1,
                                                    3 * u(g), 2 * u(g), 2 * u(g));
      c.prior.covariance = random_spd6(g, 1e-4);
      cases.push_back(c);
    }
  }
  return cases;
}

}  // namespace

TEST(UkfUpdate, PushThroughEqualsDenseOnProximityModel) {
  std::mt19937 g(21);
  auto backend = std::make_shared<test::BruteForceBackend>(geometry::make_box(0.24, 0.17, 0.055));
  const geometry::SimdLevel before = geometry::simd_level();
  for (const ProximityCase& c : proximity_cases(g)) {
    const mupf::ProximityModel model(backend, c.points, c.noise);
    const mupf::PoseGaussian& prior = c.prior;
    for (const mupf::UnscentedParameters p :
         {mupf::UnscentedParameters{1.0, 2.0, 0.0}, {0.3, 2.0, 0.0}}) {
      const mupf::UnscentedTransform ut(6, p);
      mupf::UkfWorkspace ws;
      const auto b = mupf::ukf_correct(prior, model, ut, ws, mupf::UkfSolver::dense, 1e-300);
      for (geometry::SimdLevel level : levels()) {
        geometry::set_simd_level(level);
        const auto a =
            mupf::ukf_correct(prior, model, ut, ws, mupf::UkfSolver::push_through, 1e-300);
        const std::string where = std::string(geometry::simd_level_name(level)) +
                                  ", m = " + std::to_string(c.points.size());
        EXPECT_LT(a.mean.ominus(b.mean).norm(), 1e-9) << where;
        EXPECT_LT((a.covariance - b.covariance).norm(), 1e-9) << where;
        if (c.points.size() > 1) {
          EXPECT_GT(a.mean.ominus(prior.mean).norm(), 1e-4) << where;  // the update did something
        }
      }
    }
  }
  geometry::set_simd_level(before);
}

// Every level's moments kernel performs the portable one's operations: the same bits.
TEST(UkfUpdate, SimdLevelsGiveThePortableBits) {
  ASSERT_GT(levels().size(), 1u) << "no SIMD level to compare on this machine";
  std::mt19937 g(22);
  auto backend = std::make_shared<test::BruteForceBackend>(geometry::make_box(0.24, 0.17, 0.055));
  const geometry::SimdLevel before = geometry::simd_level();
  for (const ProximityCase& c : proximity_cases(g)) {
    const mupf::ProximityModel model(backend, c.points, c.noise);
    const mupf::PoseGaussian& prior = c.prior;
    const mupf::UnscentedTransform ut(6, {0.5, 2.0, 0.0});
    mupf::UkfWorkspace ws;
    geometry::set_simd_level(geometry::SimdLevel::portable);
    const auto a = mupf::ukf_correct(prior, model, ut, ws);
    for (geometry::SimdLevel level : levels()) {
      geometry::set_simd_level(level);
      const auto b = mupf::ukf_correct(prior, model, ut, ws);
      const std::string where = std::string(geometry::simd_level_name(level)) +
                                ", m = " + std::to_string(c.points.size());
      EXPECT_EQ(a.mean.position, b.mean.position) << where;
      EXPECT_EQ(a.mean.orientation.coeffs(), b.mean.orientation.coeffs()) << where;
      EXPECT_EQ(a.covariance, b.covariance) << where;
    }
  }
  geometry::set_simd_level(before);
}
