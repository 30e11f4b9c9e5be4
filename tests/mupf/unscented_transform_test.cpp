// The unscented transform against analytic Gaussian moments.
#include "vtloc/mupf/unscented_transform.h"

#include <gtest/gtest.h>

#include <random>

using namespace vtloc;
using mupf::UnscentedParameters;
using mupf::UnscentedTransform;

namespace {

Eigen::MatrixXd random_spd(int n, std::mt19937& g) {
  std::normal_distribution<double> d;
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < a.size(); ++i) a.data()[i] = d(g);
  return a * a.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
}

}  // namespace

TEST(UnscentedTransform, LambdaAndWeightsFollowAlphaKappaAndN) {
  UnscentedTransform ut(6, {0.3, 2.0, 0.0});
  EXPECT_NEAR(ut.lambda(), 0.09 * 6 - 6, 1e-12);
  ut.set_parameters({1.0, 2.0, 0.0});  // α changed: λ must follow (the original kept it stale)
  EXPECT_NEAR(ut.lambda(), 0.0, 1e-12);
  EXPECT_NEAR(ut.mean_weights()[0], 0.0, 1e-12);
  EXPECT_NEAR(ut.cov_weights()[0], 2.0, 1e-12);
  EXPECT_NEAR(ut.mean_weights()[1], 1.0 / 12.0, 1e-12);
  ut.set_dimension(3);  // n changed
  ut.set_parameters({0.5, 2.0, 1.0});
  EXPECT_NEAR(ut.lambda(), 0.25 * 4 - 3, 1e-12);
  EXPECT_EQ(ut.sigma_count(), 7);
  EXPECT_NEAR(ut.mean_weights().sum(), 1.0, 1e-12);
}

TEST(UnscentedTransform, InvalidParametersThrow) {
  EXPECT_THROW(UnscentedTransform(0), std::invalid_argument);
  EXPECT_THROW(UnscentedTransform(6, {0.0, 2.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(UnscentedTransform(6, {1.0, 2.0, -6.0}), std::invalid_argument);
}

TEST(UnscentedTransform, ExactForLinearFunctions) {
  std::mt19937 g(3);
  for (const UnscentedParameters p :
       {UnscentedParameters{1.0, 2.0, 0.0}, {0.3, 2.0, 0.0}, {0.7, 0.0, 1.0}}) {
    const int n = 4;
    UnscentedTransform ut(n, p);
    const Eigen::MatrixXd cov = random_spd(n, g);
    const Eigen::VectorXd mean = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
    Eigen::MatrixXd a = Eigen::MatrixXd::Random(3, n);
    Eigen::VectorXd b(3);
    b << 0.5, -1.0, 2.0;
    const Eigen::MatrixXd x = ut.sigma_points(mean, cov);
    const Eigen::MatrixXd y = (a * x).colwise() + b;
    Eigen::VectorXd ym;
    Eigen::MatrixXd yc;
    ut.statistics(y, ym, yc);
    // Covariance weights carry the extra (1 − α² + β) on the centre, which a linear map's
    // deviations (zero at the centre) never see: the covariance is exact for any β.
    EXPECT_LT((ym - (a * mean + b)).norm(), 1e-10);
    EXPECT_LT((yc - a * cov * a.transpose()).norm(), 1e-10);
  }
}

TEST(UnscentedTransform, QuadraticMeanExactAndCovarianceExactWithMatchedKurtosis) {
  std::mt19937 g(5);
  // Mean of xᵀBx for X ~ N(m, P) is mᵀBm + tr(BP), for any α, κ.
  const int n = 3;
  const Eigen::MatrixXd cov = random_spd(n, g);
  Eigen::VectorXd mean(3);
  mean << 0.3, -0.2, 1.1;
  Eigen::MatrixXd bq = random_spd(n, g);
  for (const UnscentedParameters p : {UnscentedParameters{1.0, 2.0, 0.0}, {0.5, 2.0, 2.0}}) {
    UnscentedTransform ut(n, p);
    const Eigen::MatrixXd x = ut.sigma_points(mean, cov);
    Eigen::MatrixXd y(1, x.cols());
    for (int j = 0; j < x.cols(); ++j) y(0, j) = x.col(j).dot(bq * x.col(j));
    Eigen::VectorXd ym;
    Eigen::MatrixXd yc;
    ut.statistics(y, ym, yc);
    EXPECT_NEAR(ym[0], mean.dot(bq * mean) + (bq * cov).trace(), 1e-10);
  }
  // Scalar x², n = 1, α = 1, κ = 2 (n + κ = 3 matches the Gaussian kurtosis), β = 0:
  // Var(x²) = 4 m² s² + 2 s⁴ exactly.
  UnscentedTransform ut(1, {1.0, 0.0, 2.0});
  const double m = 0.7, s = 0.4;
  Eigen::VectorXd mv(1);
  mv << m;
  Eigen::MatrixXd cv(1, 1);
  cv << s * s;
  const Eigen::MatrixXd x = ut.sigma_points(mv, cv);
  const Eigen::MatrixXd y = x.array().square().matrix();
  Eigen::VectorXd ym;
  Eigen::MatrixXd yc;
  ut.statistics(y, ym, yc);
  EXPECT_NEAR(ym[0], m * m + s * s, 1e-12);
  EXPECT_NEAR(yc(0, 0), 4 * m * m * s * s + 2 * s * s * s * s, 1e-12);
}

TEST(UnscentedTransform, PoseOffsetsReproduceTheCovariance) {
  std::mt19937 g(9);
  UnscentedTransform ut(6, {0.5, 2.0, 0.0});
  const geometry::Matrix6 cov = random_spd(6, g);
  const auto d = ut.pose_offsets(cov);
  geometry::Matrix6 c = geometry::Matrix6::Zero();
  geometry::Vector6 mean = geometry::Vector6::Zero();
  for (int j = 0; j < 13; ++j) mean += ut.mean_weights()[j] * d.col(j);
  for (int j = 1; j < 13; ++j) c += ut.cov_weights()[j] * d.col(j) * d.col(j).transpose();
  EXPECT_LT(mean.norm(), 1e-12);
  EXPECT_LT((c - cov).norm(), 1e-10);
}

TEST(UnscentedTransform, NonPositiveDefiniteCovarianceFallsBackWithoutNaN) {
  UnscentedTransform ut(6);
  geometry::Matrix6 cov = geometry::Matrix6::Zero();
  cov(0, 0) = 1e-4;
  cov(3, 3) = -1e-18;  // rounding noise
  const auto d = ut.pose_offsets(cov);
  EXPECT_TRUE(d.allFinite());
}

TEST(UnscentedTransform, MeanPoseAveragesQuaternionsSignInvariantly) {
  std::vector<geometry::Pose> poses(2);
  poses[0].orientation = geometry::exp_so3(geometry::Vector3(0, 0, 0.2));
  poses[1].orientation = geometry::exp_so3(geometry::Vector3(0, 0, -0.2));
  poses[1].orientation.coeffs() *= -1.0;  // same rotation, opposite sign
  poses[0].position = geometry::Vector3(1, 0, 0);
  Eigen::VectorXd w(2);
  w << 0.5, 0.5;
  const geometry::Pose m = mupf::mean_pose(poses, w);
  EXPECT_NEAR(m.position.x(), 0.5, 1e-12);
  EXPECT_NEAR(geometry::rotation_angle_between(m.orientation, Eigen::Quaterniond::Identity()), 0.0,
              1e-9);
}
