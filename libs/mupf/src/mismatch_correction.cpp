#include "vtloc/mupf/mismatch_correction.h"

namespace vtloc::mupf {

MismatchCorrection::MismatchCorrection(const geometry::Pose& tactile_estimate,
                                       const geometry::Pose& visual_estimate)
    : offset_(tactile_estimate.inverse() * visual_estimate), known_(true) {}

geometry::Pose MismatchCorrection::correction(const geometry::Pose& now) const {
  if (!known_) return geometry::Pose::identity();
  return now * offset_ * now.inverse();
}

std::vector<geometry::Vector3> MismatchCorrection::correct(
    const std::vector<geometry::Vector3>& raw, const geometry::Pose& now) const {
  const geometry::Pose c = correction(now);
  std::vector<geometry::Vector3> out(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) out[i] = c.transform(raw[i]);
  return out;
}

}  // namespace vtloc::mupf
