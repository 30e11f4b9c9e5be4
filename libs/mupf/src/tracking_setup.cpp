#include "vtloc/mupf/tracking_setup.h"

#include <stdexcept>

#include "vtloc/mupf/prior.h"

namespace vtloc::mupf {

namespace {
constexpr std::uint64_t kParticleStream = 0x2545f4914f6cdd1dULL;  // apart from the filter's
}

FilterConfig tracking_filter_config(FilterConfig c, const TrackingSetup& t) {
  c.particles = t.particles;
  c.process_noise = t.process_noise;
  c.resample_threshold = t.resample_threshold;
  c.burn_in_steps = 0;
  c.resample_min_step = 0;
  c.memory = MemoryMode::off;
  c.memory_window = 1;
  return c;
}

std::optional<geometry::Matrix6> push_aligned_noise(const geometry::Vector6& q, double ratio,
                                                    const MotionInput& u) {
  if (ratio == 1.0) return std::nullopt;
  // A step that turns faster than kMaxPushTurnRate is not a push (encoders measure a pushing
  // wrist that turns by a few µrad per step: that is still a push).
  const double turn = geometry::log_so3(u.displacement.orientation).norm();
  if (turn > kMaxPushTurnRate * u.dt) return std::nullopt;
  geometry::Vector3 along = u.displacement.position;
  along.z() = 0.0;
  if (!(along.norm() > 1e-9)) return std::nullopt;
  along.normalize();
  const geometry::Vector3 across = geometry::Vector3::UnitZ().cross(along);
  geometry::Matrix6 out = q.asDiagonal();
  out.topLeftCorner<2, 2>() = q[0] * (along.head<2>() * along.head<2>().transpose()) +
                              ratio * q[0] * (across.head<2>() * across.head<2>().transpose());
  return out;
}

TactileTracker make_tactile_tracker(const FilterConfig& model, const TrackingSetup& tracking,
                                    const MatchingSetup& matching,
                                    std::shared_ptr<const geometry::NearestPointBackend> backend,
                                    const geometry::Pose& start, bool corrected) {
  if (!(tracking.push_cross_noise_ratio >= 0.0))
    throw std::invalid_argument("tracking: push_cross_noise_ratio must be >= 0");
  if (!(tracking.push_window >= 0.0 && tracking.push_window <= 10.0))
    throw std::invalid_argument("tracking: push_window must be in [0, 10] s");
  if (!(tracking.contact_persistence >= 1 && tracking.contact_persistence <= 100))
    throw std::invalid_argument("tracking: contact_persistence must be in [1, 100]");
  FilterConfig config = tracking_filter_config(model, tracking);
  config.validate();
  TactileTrackerOptions options;
  options.corrected = corrected;
  options.mean_estimate = tracking.mean_estimate;
  options.mismatch_frame = matching.frame;
  options.push_cross_noise_ratio = tracking.push_cross_noise_ratio;
  options.push_window = tracking.push_window;
  options.contact_persistence = static_cast<std::size_t>(tracking.contact_persistence);
  return TactileTracker(
      config, std::move(backend), start,
      particles_around(start, config.particles, tracking.start_position_sigma,
                       tracking.start_rotation_sigma, config.seed ^ kParticleStream),
      options);
}

}  // namespace vtloc::mupf
