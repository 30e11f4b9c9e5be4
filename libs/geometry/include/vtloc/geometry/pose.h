#pragma once
// Rigid poses: position plus unit quaternion, with the tangent-space operations the filter uses.
//
// Conventions (fixed for the whole project):
//  * A pose maps object-frame points to the root frame: p_root = R * p_obj + t.
//  * Tangent vectors are [dt; dθ] (Vector6): a translation and a rotation vector, the rotation
//    applied on the left, in the root frame: (x ⊕ d).R = Exp(dθ) * x.R, (x ⊕ d).t = x.t + dt.
//    This is the R³ × SO(3) manifold of the state, not SE(3)'s coupled exponential
//    (se3_exp / se3_log provide that separately).
//  * Euler ZYX as in the thesis: R = Rz(phi) * Ry(theta) * Rx(psi), returned as (phi, theta, psi).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vtloc::geometry {

using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix3 = Eigen::Matrix3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// SO(3) exponential: rotation vector -> unit quaternion (accurate near zero).
Eigen::Quaterniond exp_so3(const Vector3& rotation_vector);
/// SO(3) logarithm: unit quaternion -> rotation vector with angle in [0, pi].
Vector3 log_so3(const Eigen::Quaterniond& q);
/// Angle in [0, pi] of the relative rotation a^-1 * b.
double rotation_angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

struct Pose {
  Vector3 position = Vector3::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

  static Pose identity() { return {}; }
  static Pose from_euler_zyx(const Vector3& position, double phi, double theta, double psi);
  static Pose from_isometry(const Eigen::Isometry3d& iso);

  /// (phi, theta, psi) with R = Rz(phi) Ry(theta) Rx(psi); theta in [-pi/2, pi/2].
  Vector3 euler_zyx() const;
  Matrix3 rotation() const { return orientation.toRotationMatrix(); }
  Eigen::Isometry3d isometry() const;

  /// Object frame -> root frame.
  Vector3 transform(const Vector3& p_object) const { return orientation * p_object + position; }
  /// Root frame -> object frame.
  Vector3 inverse_transform(const Vector3& p_root) const {
    return orientation.conjugate() * (p_root - position);
  }
  Pose inverse() const;
  /// Composition: (a * b).transform(p) == a.transform(b.transform(p)).
  Pose operator*(const Pose& other) const;

  /// x ⊕ d (see conventions above).
  Pose oplus(const Vector6& delta) const;
  /// this ⊖ reference: the d with reference ⊕ d == this (rotation angle of d in [0, pi]).
  Vector6 ominus(const Pose& reference) const;
};

/// SE(3) exponential and logarithm of twists [v; w] (coupled translation).
Pose se3_exp(const Vector6& twist);
Vector6 se3_log(const Pose& pose);

/// Pose of a camera optical frame (z forward, x right, y down) at `eye` looking at `target`,
/// with the frame's z as "up". Throws std::invalid_argument if eye == target or the view is
/// vertical.
Pose look_at(const Vector3& eye, const Vector3& target);

}  // namespace vtloc::geometry
