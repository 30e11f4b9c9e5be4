#include "image_camera.h"

#include <stdexcept>

namespace vtloc::viewer {

std::optional<Eigen::Vector2d> ImageCamera::project_optical(const geometry::Vector3& p,
                                                            double near) const {
  if (!(p.z() >= near)) return std::nullopt;
  return Eigen::Vector2d(cx + fx * p.x() / p.z(), cy + fy * p.y() / p.z());
}

geometry::Vector3 ImageCamera::to_optical(const geometry::Vector3& root) const {
  return optical_to_root.orientation.conjugate() * (root - optical_to_root.position);
}

geometry::Pose look_at_z_up(const geometry::Vector3& eye, const geometry::Vector3& target) {
  const geometry::Vector3 view = target - eye;
  if (!(view.norm() > 1e-9)) throw std::invalid_argument("eye and target coincide");
  const geometry::Vector3 forward = view.normalized();
  const geometry::Vector3 right_unnormalised = forward.cross(geometry::Vector3::UnitZ());
  if (!(right_unnormalised.norm() > 1e-9)) throw std::invalid_argument("the view is vertical");
  Eigen::Matrix3d axes;  // columns: the optical x (right), y (down), z (forward) in the root
  axes << right_unnormalised.normalized(), forward.cross(right_unnormalised.normalized()), forward;
  geometry::Pose pose;
  pose.position = eye;
  pose.orientation = Eigen::Quaterniond(axes).normalized();
  return pose;
}

}  // namespace vtloc::viewer
