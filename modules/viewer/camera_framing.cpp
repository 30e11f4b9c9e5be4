#include "camera_framing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vtloc::viewer {

CameraPose fixed_camera(const CameraSettings& camera) { return {camera.eye, camera.target}; }

std::vector<geometry::Vector3> bounding_box_corners(
    const std::vector<geometry::Vector3>& vertices) {
  if (vertices.empty()) return {};
  geometry::Vector3 lo = vertices.front(), hi = vertices.front();
  for (const auto& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  std::vector<geometry::Vector3> corners;
  for (int i = 0; i < 8; ++i)
    corners.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  return corners;
}

std::vector<geometry::Vector3> framing_points(const Scene& scene,
                                              const std::vector<geometry::Vector3>& model_box,
                                              double axes_length) {
  std::vector<geometry::Vector3> points;
  for (const auto* pose : {&scene.estimate, &scene.truth, &scene.tracker})
    if (*pose)
      for (const auto& c : model_box)
        points.push_back((*pose)->position + (*pose)->orientation * c);
  for (const auto& c : bounding_box_corners(scene.cloud)) points.push_back(c);
  points.insert(points.end(), scene.contacts.begin(), scene.contacts.end());
  if (scene.hand) {
    points.push_back(scene.hand->wrist);
    points.insert(points.end(), scene.hand->fingertips.begin(), scene.hand->fingertips.end());
  }
  if (axes_length > 0 && !points.empty()) {  // the axes alone are no reason to move
    points.push_back(geometry::Vector3::Zero());
    for (int i = 0; i < 3; ++i) points.push_back(axes_length * geometry::Vector3::Unit(i));
  }
  return points;
}

std::optional<CameraPose> frame_points(const std::vector<geometry::Vector3>& points,
                                       const CameraSettings& camera) {
  if (points.empty()) return std::nullopt;
  geometry::Vector3 lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const geometry::Vector3 centre = 0.5 * (lo + hi);
  double radius = 0.0;
  for (const auto& p : points) radius = std::max(radius, (p - centre).norm());
  radius = std::max(radius * camera.margin, camera.min_radius);
  const double half_v = camera.fov_deg * std::numbers::pi / 360.0;
  const double aspect = static_cast<double>(camera.width) / camera.height;
  const double half_h = std::atan(std::tan(half_v) * aspect);
  const double distance = radius / std::sin(std::min(half_v, half_h));
  const geometry::Vector3 forward = (camera.target - camera.eye).normalized();
  return CameraPose{centre - distance * forward, centre};
}

CameraPose CameraFollower::update(const CameraPose& goal, double dt) {
  if (!current_ || follow_time_ <= 0) {
    current_ = goal;
    return goal;
  }
  const double a = 1.0 - std::exp(-std::max(dt, 0.0) / follow_time_);
  current_->eye += a * (goal.eye - current_->eye);
  current_->target += a * (goal.target - current_->target);
  return *current_;
}

}  // namespace vtloc::viewer
