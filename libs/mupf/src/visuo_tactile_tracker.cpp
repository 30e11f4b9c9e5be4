#include "vtloc/mupf/visuo_tactile_tracker.h"

namespace vtloc::mupf {

VisuoTactileTracker::VisuoTactileTracker(const PointFilter& main, const FilterConfig& aux_config)
    : main_(main), aux_(aux_config, main.backend()) {
  aux_.initialise(main.core().particles());
}

StepResult VisuoTactileTracker::match(const std::vector<geometry::Vector3>& raw,
                                      const MotionInput& input) {
  PointStep s;
  s.points = raw;
  s.modality = Modality::tactile;
  s.input = input;
  return aux_.step(s);
}

void VisuoTactileTracker::finish_matching() {
  correction_ = MismatchCorrection(aux_.map_estimate(), main_.map_estimate());
}

StepResult VisuoTactileTracker::track(const std::vector<geometry::Vector3>& raw,
                                      const MotionInput& input) {
  // The correction follows the auxiliary estimate of the previous cycle (the pose the raw points
  // are measured against), then the auxiliary filter moves on with the raw points.
  const geometry::Pose tac = aux_.map_estimate();
  match(raw, input);
  PointStep s;
  s.points = correction_.correct(raw, tac);
  s.modality = Modality::tactile;
  s.input = input;
  return main_.step(s);
}

}  // namespace vtloc::mupf
