#pragma once
// Tactile tracking as the module runs it, once per cycle: the hand velocity (held, or zero when
// it went stale) is integrated into the known displacement, and the library's tracker
// (mupf::TactileTracker, the one vtloc-experiment uses) steps with the fresh contact points when
// there are some, or predicts only when the hand moved without touching. Time comes in as an
// argument; the module owns the clock.
#include <cstdint>
#include <memory>
#include <optional>

#include "localizer_settings.h"
#include "point_messages.h"
#include "vtloc/mupf/motion_model.h"
#include "vtloc/mupf/tactile_tracker.h"

namespace vtloc::localizer {

class TactileTracker {
 public:
  TactileTracker(mupf::FilterConfig config, const TrackingSettings& tracking,
                 std::shared_ptr<const geometry::NearestPointBackend> backend,
                 const geometry::Pose& start);

  enum class Step { none, prediction, contacts };
  /// One module cycle of `dt` seconds; `velocity` null = the hand is still; `contacts` null or
  /// empty = no new contacts this cycle.
  Step cycle(double dt, const HandVelocity* velocity, const Points* contacts);

  const geometry::Pose& estimate() const { return tracker_.estimate(); }
  std::uint64_t steps() const { return tracker_.main().core().step_count(); }
  int particles() const { return tracker_.main().core().config().particles; }

 private:
  mupf::TactileTracker tracker_;
  mupf::InputAccumulator input_;
  double max_dt_;
};

}  // namespace vtloc::localizer
