#include "vtloc/mupf/mismatch_correction.h"

namespace vtloc::mupf {

const char* to_string(MismatchFrame f) { return f == MismatchFrame::hand ? "hand" : "root"; }

MismatchCorrection::MismatchCorrection(const geometry::Pose& tactile_estimate,
                                       const geometry::Pose& visual_estimate, MismatchFrame frame)
    : offset_(tactile_estimate.inverse() * visual_estimate),
      matched_(visual_estimate * tactile_estimate.inverse()),
      frame_(frame),
      known_(true) {}

geometry::Pose MismatchCorrection::matched() const {
  return known_ ? matched_ : geometry::Pose::identity();
}

geometry::Pose MismatchCorrection::correction(const geometry::Pose& now) const {
  if (!known_) return geometry::Pose::identity();
  if (frame_ == MismatchFrame::root) return matched_;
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
