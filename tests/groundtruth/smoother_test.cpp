// Constant-velocity smoother: exact on noise-free constant-velocity tracks, against an
// independently written scalar steady-state Kalman variance on a noisy stationary track,
// yaw continuity across +-pi, pass-through of the other Euler angles, bad inputs.
#include "vtloc/groundtruth/smoother.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace vtloc::groundtruth {
namespace {

using geometry::Pose;
using geometry::Vector3;

double wrapped_difference(double a, double b) {
  return std::remainder(a - b, 2.0 * std::numbers::pi);
}

TEST(PoseSmoother, ConstantVelocityTrackIsFollowedExactly) {
  PoseSmoother smoother;
  const Vector3 p0(0.1, -0.2, 0.05), v(0.03, -0.01, 0.02);
  const double yaw0 = 2.9, yaw_rate = 0.4;  // crosses +pi after ~0.6 s
  const double dt = 1.0 / 30.0;
  Pose out;
  for (int k = 0; k < 300; ++k) {
    const double t = k * dt;
    const Pose truth = Pose::from_euler_zyx(p0 + t * v, yaw0 + yaw_rate * t, 0.1, -0.2);
    out = smoother.update(t, truth);
    const Vector3 e = out.euler_zyx();
    // Never a 2 pi jump, and the estimate is never far off the track.
    EXPECT_LT(std::abs(wrapped_difference(e[0], yaw0 + yaw_rate * t)), 0.05) << k;
    EXPECT_NEAR(e[1], 0.1, 1e-9);
    EXPECT_NEAR(e[2], -0.2, 1e-9);
    if (k == 299) {
      EXPECT_LT((out.position - truth.position).norm(), 1e-6);
      EXPECT_LT(std::abs(wrapped_difference(e[0], yaw0 + yaw_rate * t)), 1e-6);
      const auto rates = smoother.rates();
      EXPECT_NEAR(rates[0], v.x(), 1e-5);
      EXPECT_NEAR(rates[1], v.y(), 1e-5);
      EXPECT_NEAR(rates[2], v.z(), 1e-5);
      EXPECT_NEAR(rates[3], yaw_rate, 1e-5);
    }
  }
}

// Steady-state error variance of the value for a stationary truth: the steady-state Kalman
// gain K of the same model (Riccati recursion, written out here in matrix form), then the
// error recursion e' = (I - K H) F e + K n, n ~ N(0, r^2), to its stationary covariance.
double steady_state_variance(double r, double q, double dt) {
  Eigen::Matrix2d P = Eigen::Matrix2d::Identity(), F, Q;
  F << 1, dt, 0, 1;
  Q << q * q * dt * dt * dt / 3, q * q * dt * dt / 2, q * q * dt * dt / 2, q * q * dt;
  const Eigen::RowVector2d H(1, 0);
  Eigen::Vector2d K = Eigen::Vector2d::Zero();
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Matrix2d Pp = F * P * F.transpose() + Q;
    K = Pp * H.transpose() / (H * Pp * H.transpose() + r * r);
    P = (Eigen::Matrix2d::Identity() - K * H) * Pp;
  }
  const Eigen::Matrix2d A = (Eigen::Matrix2d::Identity() - K * H) * F;
  Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
  for (int i = 0; i < 20000; ++i) S = A * S * A.transpose() + K * (r * r) * K.transpose();
  return S(0, 0);
}

TEST(PoseSmoother, NoiseIsReducedAsTheKalmanSteadyStatePredicts) {
  SmootherConfig config;
  config.position_acceleration = 0.05;
  PoseSmoother smoother(config);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, config.position_sigma);
  const double dt = 1.0 / 30.0;
  const int n = 20000, burn_in = 200;
  double sum2_raw = 0, sum2_smooth = 0;
  for (int k = 0; k < n; ++k) {
    Pose measured;
    measured.position = Vector3(0.3 + noise(rng), noise(rng), noise(rng));
    const Pose out = smoother.update(k * dt, measured);
    if (k < burn_in) continue;
    sum2_raw += (measured.position - Vector3(0.3, 0, 0)).squaredNorm() / 3;
    sum2_smooth += (out.position - Vector3(0.3, 0, 0)).squaredNorm() / 3;
  }
  const double raw = sum2_raw / (n - burn_in), smooth = sum2_smooth / (n - burn_in);
  const double predicted =
      steady_state_variance(config.position_sigma, config.position_acceleration, dt);
  std::printf("[measure] stationary: raw std %.3f mm, smoothed %.3f mm, predicted %.3f mm\n",
              std::sqrt(raw) * 1e3, std::sqrt(smooth) * 1e3, std::sqrt(predicted) * 1e3);
  EXPECT_NEAR(std::sqrt(raw), config.position_sigma, 0.03 * config.position_sigma);
  EXPECT_NEAR(smooth / predicted, 1.0, 0.08);
  EXPECT_LT(smooth, 0.5 * raw);
}

TEST(PoseSmoother, GapsRestartAndBadInputsThrow) {
  PoseSmoother smoother;
  Pose a;
  a.position = Vector3(1, 2, 3);
  smoother.update(0.0, a);
  Pose b;
  b.position = Vector3(2, 2, 3);
  // Right after a 5 s gap the new measurement is taken as is.
  const Pose out = smoother.update(5.0, b);
  EXPECT_LT((out.position - b.position).norm(), 1e-15);
  EXPECT_THROW(smoother.update(5.0, b), std::invalid_argument);
  EXPECT_THROW(smoother.update(4.0, b), std::invalid_argument);
  EXPECT_THROW(smoother.update(NAN, b), std::invalid_argument);
  Pose bad = b;
  bad.position.x() = NAN;
  EXPECT_THROW(smoother.update(6.0, bad), std::invalid_argument);
  SmootherConfig config;
  config.yaw_sigma = 0;
  try {
    PoseSmoother s(config);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("yaw_sigma"), std::string::npos);
  }
}

}  // namespace
}  // namespace vtloc::groundtruth
