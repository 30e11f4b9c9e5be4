#include "metrics.h"

#include <numbers>

#include "vtloc/geometry/sampling.h"

namespace vtloc::experiment {

ErrorMetric::ErrorMetric(const geometry::TriangleMesh& model,
                         std::shared_ptr<const geometry::NearestPointBackend> surface,
                         geometry::SymmetryGroup symmetries, std::size_t samples,
                         std::uint64_t seed)
    : surface_(std::move(surface)), symmetries_(std::move(symmetries)) {
  for (const auto& s : geometry::sample_surface(model, samples, seed)) points_.push_back(s.point);
  if (symmetries_.empty()) symmetries_.push_back(Eigen::Quaterniond::Identity());
}

PoseError ErrorMetric::operator()(const geometry::Pose& truth,
                                  const geometry::Pose& estimate) const {
  PoseError e;
  e.translation_mm = 1000.0 * geometry::translation_error(estimate, truth);
  e.rotation_deg =
      geometry::symmetric_rotation_error(estimate, truth, symmetries_) * 180.0 / std::numbers::pi;
  std::vector<geometry::Vector3> placed;
  placed.reserve(points_.size());
  for (const auto& p : points_) placed.push_back(estimate.transform(p));
  e.add_s_mm = 1000.0 * geometry::performance_index(*surface_, truth, placed);
  return e;
}

}  // namespace vtloc::experiment
