#include "vtloc/mupf/motion_model.h"

#include <cmath>
#include <stdexcept>

namespace vtloc::mupf {

geometry::Pose rigid_motion(const geometry::Vector3& translation,
                            const geometry::Vector3& rotation_vector,
                            const geometry::Vector3& pivot) {
  geometry::Pose m;
  m.orientation = geometry::exp_so3(rotation_vector);
  // p ↦ R (p − c) + c + t
  m.position = pivot - (m.orientation * pivot) + translation;
  return m;
}

geometry::Matrix6 tangent_transport(const MotionInput& u) {
  const geometry::Matrix3 r = u.displacement.rotation();
  geometry::Matrix6 a = geometry::Matrix6::Zero();
  a.topLeftCorner<3, 3>() = r;
  a.bottomRightCorner<3, 3>() = r;
  return a;
}

void InputAccumulator::set_velocity(const geometry::Vector3& linear,
                                    const geometry::Vector3& angular,
                                    const geometry::Vector3& pivot) {
  if (!linear.allFinite() || !angular.allFinite() || !pivot.allFinite())
    throw std::invalid_argument("input accumulator: velocity or pivot is not finite");
  linear_ = linear;
  angular_ = angular;
  pivot_ = pivot;
}

void InputAccumulator::advance(double dt) {
  if (!(dt >= 0.0) || !std::isfinite(dt))
    throw std::invalid_argument("input accumulator: dt must be finite and >= 0");
  if (dt == 0.0) return;
  // The pivot is a fixed root-frame point for as long as this velocity holds.
  const geometry::Pose increment = rigid_motion(linear_ * dt, angular_ * dt, pivot_);
  pending_.displacement = increment * pending_.displacement;
  pending_.dt += dt;
}

MotionInput InputAccumulator::take() {
  MotionInput out = pending_;
  pending_ = MotionInput{};
  return out;
}

void InputAccumulator::reset() { *this = InputAccumulator{}; }

}  // namespace vtloc::mupf
