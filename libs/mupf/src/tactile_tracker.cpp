#include "vtloc/mupf/tactile_tracker.h"

#include <stdexcept>

#include "vtloc/mupf/tracking_setup.h"

namespace vtloc::mupf {

namespace {

FilterConfig point_samples(FilterConfig c) {
  c.carry_covariance = false;
  return c;
}

PointStep tactile_step(const std::vector<geometry::Vector3>& points, const MotionInput& input) {
  PointStep s;
  s.points = points;
  s.modality = Modality::tactile;
  s.input = input;
  return s;
}

}  // namespace

TactileTracker::TactileTracker(FilterConfig config,
                               std::shared_ptr<const geometry::NearestPointBackend> backend,
                               const geometry::Pose& visual_estimate, ParticleSet particles,
                               TactileTrackerOptions options)
    : options_(options),
      persistence_({options.contact_persistence, ContactPersistenceOptions{}.radius}),
      main_(point_samples(config), backend),
      aux_(point_samples(config), backend),
      visual_(visual_estimate),
      estimate_(visual_estimate) {
  if (options_.corrected) aux_.initialise(particles);
  main_.initialise(std::move(particles));
}

const geometry::Pose& TactileTracker::estimate_of(const PointFilter& f) const {
  return options_.mean_estimate ? f.mean_estimate() : f.map_estimate();
}

StepResult TactileTracker::match(const std::vector<geometry::Vector3>& raw,
                                 const MotionInput& input) {
  if (!options_.corrected) throw std::logic_error("tactile tracker: match() needs corrected");
  const StepResult r = aux_.step(tactile_step(persistence_.filter(raw), input));
  correction_ = MismatchCorrection(estimate_of(aux_), visual_, options_.mismatch_frame);
  return r;
}

MotionInput TactileTracker::recent_motion(const MotionInput& input) {
  recent_.push_back(input);
  double span = 0.0;
  for (const MotionInput& u : recent_) span += u.dt;
  while (recent_.size() > 1 && span - recent_.front().dt >= options_.push_window) {
    span -= recent_.front().dt;
    recent_.pop_front();
  }
  MotionInput window;
  for (const MotionInput& u : recent_) {
    window.displacement = u.displacement * window.displacement;
    window.dt += u.dt;
  }
  return window;
}

StepResult TactileTracker::track(const std::vector<geometry::Vector3>& all_raw,
                                 const MotionInput& given) {
  const std::vector<geometry::Vector3> raw = persistence_.filter(all_raw);
  MotionInput input = given;
  const MotionInput recent = recent_motion(given);
  if (!input.process_noise) {
    // The push's direction from the recent motion, the noise for this step's dt.
    const auto q = push_aligned_noise(main_.core().config().process_noise,
                                      options_.push_cross_noise_ratio, recent);
    input.process_noise = q;
  }
  if (correction_.known()) {
    // A root-frame correction does not depend on the auxiliary estimate any more.
    if (correction_.frame() == MismatchFrame::hand) aux_.step(tactile_step(raw, input));
    last_points_ = correction_.correct(raw, estimate_of(aux_));
  } else {
    last_points_ = raw;
  }
  const StepResult r = main_.step(tactile_step(last_points_, input));
  estimate_ = estimate_of(main_);
  return r;
}

}  // namespace vtloc::mupf
