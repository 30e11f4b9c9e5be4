#pragma once
// Tactile tracking as the module runs it, once per cycle: the hand's displacement since the last
// cycle (integrated by the module over the velocity messages' time stamps) is the known motion,
// and the filter steps with the fresh contact points when there are some, or predicts only when
// the hand moved without touching. Time and motion come in as arguments.
#include <cstdint>
#include <memory>
#include <optional>

#include "localizer_settings.h"
#include "point_messages.h"
#include "vtloc/mupf/motion_model.h"
#include "vtloc/mupf/point_filter.h"

namespace vtloc::localizer {

/// N particles around `center`: tangent offsets N(0, diag(σ_p², σ_p², σ_p², σ_r², σ_r², σ_r²)),
/// each with that covariance; particle i draws from stream (seed, 0, i).
mupf::ParticleSet particles_around(const geometry::Pose& center, int count, double sigma_position,
                                   double sigma_rotation, std::uint64_t seed);

class TactileTracker {
 public:
  TactileTracker(mupf::FilterConfig config, const TrackingSettings& tracking,
                 std::shared_ptr<const geometry::NearestPointBackend> backend,
                 const geometry::Pose& start);

  enum class Step { none, prediction, contacts };
  /// One module cycle: `motion` is the hand's displacement since the previous cycle (identity:
  /// still); `contacts` null or empty = no new contacts this cycle.
  Step cycle(const mupf::MotionInput& motion, const Points* contacts);

  const geometry::Pose& estimate() const { return estimate_; }
  std::uint64_t steps() const { return filter_.core().step_count(); }
  int particles() const { return filter_.core().config().particles; }

 private:
  mupf::PointFilter filter_;
  geometry::Pose estimate_;
  bool mean_estimate_;
};

}  // namespace vtloc::localizer
