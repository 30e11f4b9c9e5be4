#include "tactile_tracker.h"

#include <algorithm>

#include "vtloc/mupf/random.h"

namespace vtloc::localizer {

mupf::ParticleSet particles_around(const geometry::Pose& center, int count, double sigma_position,
                                   double sigma_rotation, std::uint64_t seed) {
  mupf::ParticleSet set(static_cast<std::size_t>(count));
  geometry::Matrix6 cov = geometry::Matrix6::Zero();
  for (int i = 0; i < 6; ++i) {
    const double s = i < 3 ? sigma_position : sigma_rotation;
    cov(i, i) = s * s;
  }
  for (std::size_t i = 0; i < set.size(); ++i) {
    mupf::Rng rng(mupf::stream_seed(seed, 0, i));
    geometry::Vector6 d = rng.normal6();
    d.head<3>() *= sigma_position;
    d.tail<3>() *= sigma_rotation;
    set[i].state = center.oplus(d);
    set[i].covariance = cov;
    set[i].log_weight = 0.0;
  }
  return set;
}

namespace {

mupf::FilterConfig tracking_config(mupf::FilterConfig c, const TrackingSettings& t) {
  if (t.particles > 0) c.particles = t.particles;
  c.process_noise = t.process_noise;
  c.burn_in_steps = 0;
  c.resample_min_step = 0;
  c.carry_covariance = false;  // particles are point samples while tracking
  return c;
}

}  // namespace

TactileTracker::TactileTracker(mupf::FilterConfig config, const TrackingSettings& tracking,
                               std::shared_ptr<const geometry::NearestPointBackend> backend,
                               const geometry::Pose& start)
    : filter_(tracking_config(std::move(config), tracking), std::move(backend)),
      estimate_(start),
      mean_estimate_(tracking.mean_estimate) {
  const auto& c = filter_.core().config();
  filter_.initialise(particles_around(start, c.particles, tracking.init_position_sigma,
                                      tracking.init_rotation_sigma, c.seed));
}

TactileTracker::Step TactileTracker::cycle(const mupf::MotionInput& motion,
                                           const Points* contacts) {
  const bool touching = contacts != nullptr && !contacts->empty();
  const bool moved = motion.displacement.position.squaredNorm() > 0 ||
                     motion.displacement.orientation.vec().squaredNorm() > 0;
  // A still, untouched object does not diffuse: idle time is not process time.
  if (!touching && !moved) return Step::none;
  mupf::PointStep step;
  step.modality = mupf::Modality::tactile;
  step.input = motion;
  if (touching) step.points = *contacts;
  filter_.step(step);
  // The MAP picks one particle, which jumps along directions the contacts do not observe; the
  // mean is smoother (measured in the simulated push: 3.4 mm instead of 8.8 mm RMSE).
  estimate_ = mean_estimate_ ? filter_.mean_estimate() : filter_.map_estimate();
  return touching ? Step::contacts : Step::prediction;
}

}  // namespace vtloc::localizer
