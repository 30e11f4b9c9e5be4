#pragma once
// Motion model x_k = f(x_{k−1}, u_k) ⊕ w, w ~ N(0, Q·Δt) with Q given per second.
// The input u_k is the known rigid displacement of the object since the last filter step: the
// integral of the hand's linear velocity (and optionally an angular velocity about a pivot) under a
// zero-order hold, accumulated across skipped steps by InputAccumulator.
#include <optional>

#include "vtloc/geometry/pose.h"

namespace vtloc::mupf {

/// The known displacement over one filter step: f(x, u) = displacement * x (root frame), and Δt.
struct MotionInput {
  geometry::Pose displacement = geometry::Pose::identity();
  double dt = 0.0;  // s, scales the process noise Q
  /// When set, this step's Q per second (symmetric, positive semi-definite, tangent coordinates
  /// [translation; rotation]) instead of FilterConfig::process_noise: e.g. a translational noise
  /// aligned with the pushing direction. Its diagonal is floored like the configured one.
  std::optional<geometry::Matrix6> process_noise;
};

/// f(x, u): the object pose moved by the known displacement.
inline geometry::Pose apply_motion(const geometry::Pose& x, const MotionInput& u) {
  return u.displacement * x;
}

/// The map of tangent perturbations through f: f(x ⊕ δ, u) = f(x, u) ⊕ (A·δ), exactly, with
/// A = blockdiag(R_u, R_u) for the left, root-frame perturbations of geometry::Pose (the rotation
/// of the displacement turns both the translation and the rotation vector). A covariance carried
/// through the motion becomes A·P·Aᵀ.
geometry::Matrix6 tangent_transport(const MotionInput& u);

/// Rigid motion of rotating by `rotation_vector` about `pivot` and then translating by
/// `translation` (both root frame).
geometry::Pose rigid_motion(const geometry::Vector3& translation,
                            const geometry::Vector3& rotation_vector,
                            const geometry::Vector3& pivot);

/// Integrates the commanded velocities between filter steps (zero-order hold: the velocity set
/// last holds until the next set_velocity). Skipped steps simply do not call take(), so their
/// displacement is carried into the next real step.
class InputAccumulator {
 public:
  /// Linear velocity (m/s), optional angular velocity (rad/s) about a pivot point (root frame).
  void set_velocity(const geometry::Vector3& linear,
                    const geometry::Vector3& angular = geometry::Vector3::Zero(),
                    const geometry::Vector3& pivot = geometry::Vector3::Zero());
  /// Let dt seconds pass under the held velocity.
  void advance(double dt);
  /// The accumulated input since the last take(); resets the accumulator.
  MotionInput take();
  /// Accumulated input so far, without resetting.
  const MotionInput& pending() const { return pending_; }
  /// Forget the accumulated input and the held velocity (e.g. when tracking restarts).
  void reset();

 private:
  geometry::Vector3 linear_ = geometry::Vector3::Zero();
  geometry::Vector3 angular_ = geometry::Vector3::Zero();
  geometry::Vector3 pivot_ = geometry::Vector3::Zero();
  MotionInput pending_;
};

}  // namespace vtloc::mupf
