#pragma once
// Pose errors of an estimate against the ground truth, modulo the object's symmetries
// (geometry's metrics on a fixed set of surface samples).
#include <memory>
#include <string>
#include <vector>

#include "vtloc/geometry/metrics.h"
#include "vtloc/geometry/triangle_mesh.h"

namespace vtloc::experiment {

struct PoseError {
  double translation_mm = 0.0;
  double rotation_deg = 0.0;  // smallest over the symmetry rotations
  /// ADD-S in its continuous form: mean distance of the model's surface samples placed at the
  /// estimate to the true surface (sampled ADD-S has a floor of about half the sample spacing
  /// whenever a symmetric estimate maps samples between true samples).
  double add_s_mm = 0.0;
};

class ErrorMetric {
 public:
  ErrorMetric(const geometry::TriangleMesh& model,
              std::shared_ptr<const geometry::NearestPointBackend> surface,
              geometry::SymmetryGroup symmetries, std::size_t samples, std::uint64_t seed);
  PoseError operator()(const geometry::Pose& truth, const geometry::Pose& estimate) const;

 private:
  std::vector<geometry::Vector3> points_;
  std::shared_ptr<const geometry::NearestPointBackend> surface_;
  geometry::SymmetryGroup symmetries_;
};

}  // namespace vtloc::experiment
