// Pose maps against explicit matrices, Eigen's AngleAxis, round trips and finite differences.
#include "vtloc/geometry/pose.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace vtloc::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

Matrix3 rx(double a) {
  Matrix3 m;
  m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return m;
}
Matrix3 ry(double a) {
  Matrix3 m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}
Matrix3 rz(double a) {
  Matrix3 m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}

Vector3 random_vector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

Eigen::Quaterniond random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized();
}

Pose random_pose(std::mt19937_64& rng) {
  Pose p;
  p.position = random_vector(rng, 1.0);
  p.orientation = random_rotation(rng);
  return p;
}

TEST(ExpSo3, MatchesAngleAxis) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 200; ++i) {
    const Vector3 axis = random_vector(rng, 1.0).normalized();
    const double angle = std::uniform_real_distribution<double>(0.0, kPi)(rng);
    const Matrix3 expected = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_TRUE(exp_so3(angle * axis).toRotationMatrix().isApprox(expected, 1e-12));
  }
}

TEST(ExpSo3, AccurateNearZero) {
  for (double angle : {0.0, 1e-15, 1e-10, 1e-6, 1e-4, 1.0001e-4, 1e-3}) {
    const Vector3 w = angle * Vector3(0.6, -0.8, 0.0);
    const Eigen::Quaterniond q = exp_so3(w);
    // Exact: w = cos(a/2), vec = sin(a/2) * axis.
    EXPECT_NEAR(q.w(), std::cos(angle / 2), 1e-16);
    EXPECT_NEAR(q.x(), 0.6 * std::sin(angle / 2), 1e-18 + 1e-15 * angle);
    EXPECT_NEAR(q.y(), -0.8 * std::sin(angle / 2), 1e-18 + 1e-15 * angle);
  }
}

TEST(LogSo3, RoundTripAllAngles) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 500; ++i) {
    const Vector3 axis = random_vector(rng, 1.0).normalized();
    const double angle = std::uniform_real_distribution<double>(0.0, kPi)(rng);
    const Vector3 w = angle * axis;
    EXPECT_LT((log_so3(exp_so3(w)) - w).norm(), 1e-12) << angle;
  }
}

TEST(LogSo3, NearZeroAndNearPi) {
  const Vector3 axis = Vector3(1, 2, -2).normalized();
  for (double angle : {0.0, 1e-14, 1e-9, 1e-5, 1e-3}) {
    EXPECT_LT((log_so3(exp_so3(angle * axis)) - angle * axis).norm(), 1e-16 + 1e-14 * angle);
  }
  for (double eps : {1e-3, 1e-6, 1e-9, 0.0}) {
    const double angle = kPi - eps;
    const Vector3 w = log_so3(Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)));
    EXPECT_NEAR(w.norm(), angle, 1e-12);
    EXPECT_LT((Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() -
               Eigen::AngleAxisd(angle, axis).toRotationMatrix())
                  .norm(),
              1e-12);
  }
  // Rotation slightly beyond pi: the log must pick the short way (angle <= pi).
  const Vector3 w = log_so3(Eigen::Quaterniond(Eigen::AngleAxisd(kPi + 0.1, axis)));
  EXPECT_NEAR(w.norm(), kPi - 0.1, 1e-12);
  EXPECT_LT((w.normalized() + axis).norm(), 1e-12);
}

TEST(LogSo3, SignOfQuaternionIrrelevant) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Quaterniond q = random_rotation(rng);
    Eigen::Quaterniond neg = q;
    neg.coeffs() = -neg.coeffs();
    EXPECT_LT((log_so3(q) - log_so3(neg)).norm(), 1e-12);
    EXPECT_LE(log_so3(q).norm(), kPi + 1e-15);
  }
}

TEST(RotationAngleBetween, MatchesAngleAxisOfRelativeMatrix) {
  std::mt19937_64 rng(4);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Quaterniond a = random_rotation(rng);
    const Eigen::Quaterniond b = random_rotation(rng);
    const Matrix3 rel = a.toRotationMatrix().transpose() * b.toRotationMatrix();
    // Angle from the trace, independent of the quaternion formula.
    const double expected = std::acos(std::clamp((rel.trace() - 1.0) / 2.0, -1.0, 1.0));
    EXPECT_NEAR(rotation_angle_between(a, b), expected, 1e-7);
  }
  EXPECT_NEAR(rotation_angle_between(Eigen::Quaterniond::Identity(),
                                     Eigen::Quaterniond(Eigen::AngleAxisd(1e-9, Vector3::UnitX()))),
              1e-9, 1e-20);
}

TEST(EulerZyx, MatchesExplicitMatrices) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> a(-kPi, kPi);
  std::uniform_real_distribution<double> half(-kPi / 2, kPi / 2);
  for (int i = 0; i < 200; ++i) {
    const double phi = a(rng), theta = half(rng), psi = a(rng);
    const Pose p = Pose::from_euler_zyx(Vector3(1, 2, 3), phi, theta, psi);
    const Matrix3 expected = rz(phi) * ry(theta) * rx(psi);
    EXPECT_TRUE(p.rotation().isApprox(expected, 1e-12));
    // Thesis row formula for the last row: [-s(theta), c(theta)s(psi), c(theta)c(psi)].
    EXPECT_NEAR(p.rotation()(2, 0), -std::sin(theta), 1e-12);
    EXPECT_NEAR(p.rotation()(2, 1), std::cos(theta) * std::sin(psi), 1e-12);
    const Vector3 e = p.euler_zyx();
    EXPECT_NEAR(e[0], phi, 1e-9);
    EXPECT_NEAR(e[1], theta, 1e-9);
    EXPECT_NEAR(e[2], psi, 1e-9);
  }
}

TEST(EulerZyx, GimbalLockReproducesRotation) {
  for (double theta : {kPi / 2, -kPi / 2, kPi / 2 - 1e-12}) {
    const Pose p = Pose::from_euler_zyx(Vector3::Zero(), 0.7, theta, -0.4);
    const Vector3 e = p.euler_zyx();
    EXPECT_TRUE(std::isfinite(e[0]) && std::isfinite(e[1]) && std::isfinite(e[2]));
    const Matrix3 back = rz(e[0]) * ry(e[1]) * rx(e[2]);
    EXPECT_LT((back - p.rotation()).norm(), 1e-9) << theta;
    EXPECT_NEAR(std::abs(e[1]), kPi / 2, 1e-6);
  }
}

TEST(EulerZyx, RandomRotationsRoundTrip) {
  std::mt19937_64 rng(6);
  for (int i = 0; i < 200; ++i) {
    Pose p;
    p.orientation = random_rotation(rng);
    const Vector3 e = p.euler_zyx();
    EXPECT_LE(std::abs(e[1]), kPi / 2 + 1e-15);
    EXPECT_TRUE((rz(e[0]) * ry(e[1]) * rx(e[2])).isApprox(p.rotation(), 1e-12));
  }
}

TEST(PoseAlgebra, InverseComposeTransform) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 100; ++i) {
    const Pose a = random_pose(rng), b = random_pose(rng);
    const Vector3 pt = random_vector(rng, 2.0);
    // Against 4x4 homogeneous matrices built independently.
    Eigen::Matrix4d ma = Eigen::Matrix4d::Identity(), mb = Eigen::Matrix4d::Identity();
    ma.topLeftCorner<3, 3>() = a.orientation.toRotationMatrix();
    ma.topRightCorner<3, 1>() = a.position;
    mb.topLeftCorner<3, 3>() = b.orientation.toRotationMatrix();
    mb.topRightCorner<3, 1>() = b.position;
    const Eigen::Vector4d h = ma * mb * pt.homogeneous();
    EXPECT_LT(((a * b).transform(pt) - h.head<3>()).norm(), 1e-12);
    EXPECT_LT((a.transform(b.transform(pt)) - h.head<3>()).norm(), 1e-12);
    const Eigen::Vector4d hi = ma.inverse() * pt.homogeneous();
    EXPECT_LT((a.inverse().transform(pt) - hi.head<3>()).norm(), 1e-12);
    EXPECT_LT((a.inverse_transform(pt) - hi.head<3>()).norm(), 1e-12);
    EXPECT_LT((a.isometry().matrix() - ma).norm(), 1e-12);
    const Pose back = Pose::from_isometry(a.isometry());
    EXPECT_LT((back.position - a.position).norm(), 1e-12);
    EXPECT_LT(rotation_angle_between(back.orientation, a.orientation), 1e-7);
    const Pose id = a * a.inverse();
    EXPECT_LT(id.position.norm(), 1e-12);
    EXPECT_LT(rotation_angle_between(id.orientation, Eigen::Quaterniond::Identity()), 1e-7);
  }
}

TEST(PoseAlgebra, OplusOminusRoundTrip) {
  std::mt19937_64 rng(8);
  for (int i = 0; i < 300; ++i) {
    const Pose x = random_pose(rng);
    Vector6 d;
    d.head<3>() = random_vector(rng, 0.5);
    const Vector3 axis = random_vector(rng, 1.0).normalized();
    d.tail<3>() = std::uniform_real_distribution<double>(0.0, kPi - 1e-6)(rng) * axis;
    const Pose y = x.oplus(d);
    // Convention: rotation applied on the left in the root frame, translation added.
    EXPECT_TRUE(y.rotation().isApprox(
        Eigen::AngleAxisd(d.tail<3>().norm(), axis).toRotationMatrix() * x.rotation(), 1e-12));
    EXPECT_LT((y.position - x.position - d.head<3>()).norm(), 1e-12);
    EXPECT_LT((y.ominus(x) - d).norm(), 1e-9);
    // x ⊕ (y ⊖ x) == y for arbitrary pairs.
    const Pose z = random_pose(rng);
    const Pose z2 = x.oplus(z.ominus(x));
    EXPECT_LT((z2.position - z.position).norm(), 1e-12);
    EXPECT_LT(rotation_angle_between(z2.orientation, z.orientation), 1e-7);
    EXPECT_LE(z.ominus(x).tail<3>().norm(), kPi + 1e-12);
  }
}

TEST(PoseAlgebra, OplusDerivativeIsLeftJacobianIdentity) {
  // d/dε of R(x ⊕ ε e_k) at 0 equals hat(e_k) * R (left perturbation), by central differences.
  std::mt19937_64 rng(9);
  const Pose x = random_pose(rng);
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    Vector6 d = Vector6::Zero();
    d[3 + k] = h;
    const Matrix3 diff = (x.oplus(d).rotation() - x.oplus(-d).rotation()) / (2 * h);
    Vector3 e = Vector3::Zero();
    e[k] = 1.0;
    Matrix3 hat_e;
    hat_e << 0, -e.z(), e.y(), e.z(), 0, -e.x(), -e.y(), e.x(), 0;
    EXPECT_LT((diff - hat_e * x.rotation()).norm(), 1e-8);
  }
}

TEST(Se3, ExpMatchesMatrixExponentialSeries) {
  // Independent reference: the 4x4 twist matrix exponential by a long Taylor series.
  std::mt19937_64 rng(10);
  for (int i = 0; i < 50; ++i) {
    Vector6 xi;
    xi.head<3>() = random_vector(rng, 1.0);
    xi.tail<3>() = random_vector(rng, 1.5);
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m.topLeftCorner<3, 3>() << 0, -xi[5], xi[4], xi[5], 0, -xi[3], -xi[4], xi[3], 0;
    m.topRightCorner<3, 1>() = xi.head<3>();
    Eigen::Matrix4d sum = Eigen::Matrix4d::Identity(), term = Eigen::Matrix4d::Identity();
    for (int n = 1; n < 40; ++n) {
      term = term * m / n;
      sum += term;
    }
    const Pose p = se3_exp(xi);
    EXPECT_LT((p.isometry().matrix() - sum).norm(), 1e-10);
    EXPECT_LT((se3_log(p) - xi).norm(), 1e-9);
  }
}

TEST(Se3, SmallAndNearPiAngles) {
  for (double angle : {0.0, 1e-12, 1e-7, 9e-4, 1.1e-3, 1.0, kPi - 1e-4}) {
    Vector6 xi;
    xi << 0.3, -0.2, 0.5, angle * Vector3(0, 0.6, 0.8);
    const Pose p = se3_exp(xi);
    EXPECT_LT((se3_log(p) - xi).norm(), 1e-9) << angle;
  }
  // Pure translation twist.
  Vector6 t;
  t << 1, 2, 3, 0, 0, 0;
  EXPECT_LT((se3_exp(t).position - Vector3(1, 2, 3)).norm(), 1e-15);
}

}  // namespace
}  // namespace vtloc::geometry
