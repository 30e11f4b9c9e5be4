// Pose, SO(3) and SE(3) maps. Every map has a series branch near its singular point so that the
// results stay accurate to machine precision for tiny angles, and logs stay well defined near pi.
#include "vtloc/geometry/pose.h"

#include <cmath>
#include <stdexcept>

namespace vtloc::geometry {
namespace {

Matrix3 hat(const Vector3& w) {
  Matrix3 m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

// Quaternion with non-negative scalar part: represents the same rotation with angle in [0, pi].
Eigen::Quaterniond canonical(const Eigen::Quaterniond& q) {
  Eigen::Quaterniond n = q.normalized();
  if (n.w() < 0.0) n.coeffs() = -n.coeffs();
  return n;
}

}  // namespace

Eigen::Quaterniond exp_so3(const Vector3& w) {
  const double theta2 = w.squaredNorm();
  const double theta = std::sqrt(theta2);
  double k;  // sin(theta/2) / theta
  double c;  // cos(theta/2)
  if (theta < 1e-4) {
    // Taylor series; the truncation error (theta^6 terms) is far below double precision here.
    k = 0.5 - theta2 / 48.0 + theta2 * theta2 / 3840.0;
    c = 1.0 - theta2 / 8.0 + theta2 * theta2 / 384.0;
  } else {
    k = std::sin(0.5 * theta) / theta;
    c = std::cos(0.5 * theta);
  }
  Eigen::Quaterniond q(c, k * w.x(), k * w.y(), k * w.z());
  return q.normalized();
}

Vector3 log_so3(const Eigen::Quaterniond& q_in) {
  const Eigen::Quaterniond q = canonical(q_in);
  const Vector3 v = q.vec();
  const double s = v.norm();
  // atan2 keeps full accuracy both near 0 (s small) and near pi (w small), unlike acos/asin.
  const double angle = 2.0 * std::atan2(s, q.w());
  if (s < 1e-12) {
    // angle/s -> 2/w (w ~ 1 here), with the next series term for completeness.
    return (2.0 / q.w()) * (1.0 - s * s / (3.0 * q.w() * q.w())) * v;
  }
  return (angle / s) * v;
}

double rotation_angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.normalized().conjugate() * b.normalized();
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

Pose Pose::from_euler_zyx(const Vector3& position, double phi, double theta, double psi) {
  Pose p;
  p.position = position;
  p.orientation = Eigen::AngleAxisd(phi, Vector3::UnitZ()) *
                  Eigen::AngleAxisd(theta, Vector3::UnitY()) *
                  Eigen::AngleAxisd(psi, Vector3::UnitX());
  p.orientation.normalize();
  return p;
}

Pose Pose::from_isometry(const Eigen::Isometry3d& iso) {
  Pose p;
  p.position = iso.translation();
  p.orientation = Eigen::Quaterniond(iso.rotation());
  p.orientation.normalize();
  return p;
}

Vector3 Pose::euler_zyx() const {
  const Matrix3 r = rotation();
  // R(2,0) = -sin(theta); the cos(theta) from the first column keeps theta accurate near +-pi/2.
  const double c_theta = std::hypot(r(0, 0), r(1, 0));
  const double theta = std::atan2(-r(2, 0), c_theta);
  double phi;
  double psi;
  if (c_theta < 1e-10) {
    // Gimbal lock: only phi -+ psi is defined; choose psi = 0. Then R(0,1) = -sin(phi) and
    // R(1,1) = cos(phi) for both theta = +pi/2 and theta = -pi/2.
    psi = 0.0;
    phi = std::atan2(-r(0, 1), r(1, 1));
  } else {
    phi = std::atan2(r(1, 0), r(0, 0));
    psi = std::atan2(r(2, 1), r(2, 2));
  }
  return {phi, theta, psi};
}

Eigen::Isometry3d Pose::isometry() const {
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.linear() = rotation();
  iso.translation() = position;
  return iso;
}

Pose Pose::inverse() const {
  Pose p;
  p.orientation = orientation.conjugate();
  p.position = -(p.orientation * position);
  return p;
}

Pose Pose::operator*(const Pose& other) const {
  Pose p;
  p.orientation = (orientation * other.orientation).normalized();
  p.position = orientation * other.position + position;
  return p;
}

Pose Pose::oplus(const Vector6& delta) const {
  Pose p;
  p.position = position + delta.head<3>();
  p.orientation = (exp_so3(delta.tail<3>()) * orientation).normalized();
  return p;
}

Vector6 Pose::ominus(const Pose& reference) const {
  Vector6 d;
  d.head<3>() = position - reference.position;
  d.tail<3>() = log_so3(orientation * reference.orientation.conjugate());
  return d;
}

Pose se3_exp(const Vector6& twist) {
  const Vector3 v = twist.head<3>();
  const Vector3 w = twist.tail<3>();
  const double theta2 = w.squaredNorm();
  const double theta = std::sqrt(theta2);
  double a;  // (1 - cos theta) / theta^2
  double b;  // (theta - sin theta) / theta^3
  if (theta < 1e-3) {
    a = 0.5 - theta2 / 24.0 + theta2 * theta2 / 720.0;
    b = 1.0 / 6.0 - theta2 / 120.0 + theta2 * theta2 / 5040.0;
  } else {
    a = (1.0 - std::cos(theta)) / theta2;
    b = (theta - std::sin(theta)) / (theta2 * theta);
  }
  const Matrix3 W = hat(w);
  const Matrix3 V = Matrix3::Identity() + a * W + b * W * W;
  Pose p;
  p.orientation = exp_so3(w);
  p.position = V * v;
  return p;
}

Vector6 se3_log(const Pose& pose) {
  const Vector3 w = log_so3(pose.orientation);
  const double theta2 = w.squaredNorm();
  const double theta = std::sqrt(theta2);
  double c;  // (1 - (theta/2) cot(theta/2)) / theta^2
  if (theta < 1e-3) {
    c = 1.0 / 12.0 + theta2 / 720.0 + theta2 * theta2 / 30240.0;
  } else {
    const double half = 0.5 * theta;
    c = (1.0 - half * std::cos(half) / std::sin(half)) / theta2;
  }
  const Matrix3 W = hat(w);
  const Matrix3 V_inv = Matrix3::Identity() - 0.5 * W + c * W * W;
  Vector6 twist;
  twist.head<3>() = V_inv * pose.position;
  twist.tail<3>() = w;
  return twist;
}

Pose look_at(const Vector3& eye, const Vector3& target) {
  const Vector3 forward = target - eye;
  if (forward.norm() < 1e-9) throw std::invalid_argument("look_at: eye and target coincide");
  const Vector3 z = forward.normalized();
  Vector3 x = z.cross(Vector3::UnitZ());  // image x (right) is horizontal
  if (x.norm() < 1e-9) throw std::invalid_argument("look_at: viewing direction is vertical");
  x.normalize();
  const Vector3 y = z.cross(x);  // image y points down
  Matrix3 r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = z;
  Pose p;
  p.position = eye;
  p.orientation = Eigen::Quaterniond(r).normalized();
  return p;
}

}  // namespace vtloc::geometry
