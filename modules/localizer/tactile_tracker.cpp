#include "tactile_tracker.h"

#include <algorithm>

namespace vtloc::localizer {

TactileTracker::TactileTracker(const mupf::FilterConfig& model, const mupf::TrackingSetup& tracking,
                               const mupf::MatchingSetup& matching,
                               std::shared_ptr<const geometry::NearestPointBackend> backend,
                               const geometry::Pose& start, bool corrected)
    : tracker_(mupf::make_tactile_tracker(model, tracking, matching, std::move(backend), start,
                                          corrected)) {}

void TactileTracker::match_cycle(const Points& contacts, double dt) {
  mupf::MotionInput still;
  still.dt = dt;
  last_n_eff_ = tracker_.match(contacts, still).effective_sample_size;
}

geometry::Pose TactileTracker::auxiliary_estimate() const {
  return tracker_.options().mean_estimate ? tracker_.auxiliary().mean_estimate()
                                          : tracker_.auxiliary().map_estimate();
}

TactileTracker::Step TactileTracker::cycle(const mupf::MotionInput& motion,
                                           const Points* contacts) {
  const bool touching = contacts != nullptr && !contacts->empty();
  const bool moved = motion.displacement.position.squaredNorm() > 0 ||
                     motion.displacement.orientation.vec().squaredNorm() > 0;
  // A still, untouched object does not diffuse: idle time is not process time.
  if (!touching && !moved) return Step::none;
  last_n_eff_ = tracker_.track(touching ? *contacts : std::vector<geometry::Vector3>{}, motion)
                    .effective_sample_size;
  return touching ? Step::contacts : Step::prediction;
}

}  // namespace vtloc::localizer
