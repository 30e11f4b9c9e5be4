// Pose error metrics.
#include "vtloc/geometry/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "vtloc/geometry/object_library.h"

namespace vtloc::geometry {
namespace {

Eigen::Quaterniond half_turn(const Vector3& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi, axis));
}

}  // namespace

double translation_error(const Pose& estimate, const Pose& truth) {
  return (estimate.position - truth.position).norm();
}

double rotation_error(const Pose& estimate, const Pose& truth) {
  return rotation_angle_between(truth.orientation, estimate.orientation);
}

SymmetryGroup box_symmetries() {
  return {Eigen::Quaterniond::Identity(), half_turn(Vector3::UnitX()), half_turn(Vector3::UnitY()),
          half_turn(Vector3::UnitZ())};
}

SymmetryGroup bottle_symmetries() {
  return {Eigen::Quaterniond::Identity(), half_turn(Vector3::UnitZ())};
}

SymmetryGroup symmetries_for_object(const std::string& spec) {
  if (is_box_preset(spec)) return box_symmetries();
  if (spec == "bottle") return bottle_symmetries();
  return {Eigen::Quaterniond::Identity()};
}

double symmetric_rotation_error(const Pose& estimate, const Pose& truth,
                                std::span<const Eigen::Quaterniond> symmetries) {
  double best = rotation_error(estimate, truth);
  for (const auto& s : symmetries) {
    best = std::min(best, rotation_angle_between(truth.orientation * s, estimate.orientation));
  }
  return best;
}

double add_error(const Pose& estimate, const Pose& truth, std::span<const Vector3> model_points) {
  if (model_points.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& p : model_points) sum += (estimate.transform(p) - truth.transform(p)).norm();
  return sum / static_cast<double>(model_points.size());
}

double adds_error(const Pose& estimate, const Pose& truth, std::span<const Vector3> model_points) {
  if (model_points.empty()) return 0.0;
  std::vector<Vector3> target;
  target.reserve(model_points.size());
  for (const auto& q : model_points) target.push_back(truth.transform(q));
  double sum = 0.0;
  for (const auto& p : model_points) {
    const Vector3 e = estimate.transform(p);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : target) best = std::min(best, (e - t).squaredNorm());
    sum += std::sqrt(best);
  }
  return sum / static_cast<double>(model_points.size());
}

double performance_index(const NearestPointBackend& backend, const Pose& pose,
                         std::span<const Vector3> root_points) {
  if (root_points.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& p : root_points) {
    sum += std::sqrt(backend.squared_distance(pose.inverse_transform(p)));
  }
  return sum / static_cast<double>(root_points.size());
}

}  // namespace vtloc::geometry
