#include "tactile_tracker.h"

#include <algorithm>

#include "vtloc/mupf/prior.h"

namespace vtloc::localizer {

namespace {

mupf::FilterConfig tracking_config(mupf::FilterConfig c, const TrackingSettings& t) {
  if (t.particles > 0) c.particles = t.particles;
  c.process_noise = t.process_noise;
  c.burn_in_steps = 0;
  c.resample_min_step = 0;
  return c;
}

mupf::TactileTracker make_tracker(const mupf::FilterConfig& c, const TrackingSettings& t,
                                  std::shared_ptr<const geometry::NearestPointBackend> backend,
                                  const geometry::Pose& start, bool corrected) {
  mupf::TactileTrackerOptions options;
  options.corrected = corrected;
  // The MAP picks one particle, which jumps along directions the contacts do not observe; the
  // mean is smoother (measured in the simulated push: 3.4 mm instead of 8.8 mm RMSE).
  options.mean_estimate = t.mean_estimate;
  return mupf::TactileTracker(c, std::move(backend), start,
                              mupf::particles_around(start, c.particles, t.init_position_sigma,
                                                     t.init_rotation_sigma, c.seed),
                              options);
}

}  // namespace

TactileTracker::TactileTracker(mupf::FilterConfig config, const TrackingSettings& tracking,
                               std::shared_ptr<const geometry::NearestPointBackend> backend,
                               const geometry::Pose& start, bool corrected)
    : tracker_(make_tracker(tracking_config(std::move(config), tracking), tracking,
                            std::move(backend), start, corrected)) {}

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
