#pragma once
// Tactile tracking as the module runs it, once per cycle: the hand's displacement since the last
// cycle (integrated by the module over the velocity messages' time stamps) is the known motion,
// and the library's tracker (mupf::TactileTracker, the one vtloc-experiment uses) steps with the
// fresh contact points when there are some, or predicts only when the hand moved without
// touching. Time and motion come in as arguments.
#include <cstdint>
#include <memory>
#include <optional>

#include "point_messages.h"
#include "vtloc/mupf/motion_model.h"
#include "vtloc/mupf/tactile_tracker.h"
#include "vtloc/mupf/tracking_setup.h"

namespace vtloc::localizer {

class TactileTracker {
 public:
  /// The library's assembly (mupf::make_tactile_tracker) over the localisation's measurement
  /// model `model`. `corrected`: with the visuo-tactile mismatch correction (an auxiliary filter
  /// on the raw contacts, matched by match_cycle() while the hand holds still).
  TactileTracker(const mupf::FilterConfig& model, const mupf::TrackingSetup& tracking,
                 const mupf::MatchingSetup& matching,
                 std::shared_ptr<const geometry::NearestPointBackend> backend,
                 const geometry::Pose& start, bool corrected = false);

  enum class Step { none, prediction, contacts };
  /// One module cycle: `motion` is the hand's displacement since the previous cycle (identity:
  /// still); `contacts` null or empty = no new contacts this cycle.
  Step cycle(const mupf::MotionInput& motion, const Points* contacts);

  /// One matching cycle on `contacts` (the hand still for dt): steps the auxiliary filter and
  /// re-estimates the mismatch. Throws std::logic_error when not corrected.
  void match_cycle(const Points& contacts, double dt);
  bool corrected() const { return tracker_.options().corrected; }
  /// The auxiliary filter's estimate (from the raw contacts) and the matched correction.
  geometry::Pose auxiliary_estimate() const;
  const mupf::MismatchCorrection& correction() const { return tracker_.correction(); }

  const geometry::Pose& estimate() const { return tracker_.estimate(); }
  std::uint64_t steps() const { return tracker_.main().core().step_count(); }
  int particles() const { return tracker_.main().core().config().particles; }
  /// N_eff of the last step (after weighting, before resampling).
  double last_effective_sample_size() const { return last_n_eff_; }

 private:
  mupf::TactileTracker tracker_;
  double last_n_eff_ = 0.0;
};

}  // namespace vtloc::localizer
