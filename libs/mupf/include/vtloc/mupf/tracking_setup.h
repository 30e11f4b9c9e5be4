#pragma once
// The one assembly of tactile tracking and visuo-tactile matching, used by the localizer daemon
// (RPC tactile-on, match) and by vtloc-experiment: the tracking filter's settings over the
// measurement model the localisation uses, the particles drawn around the visual estimate, and
// the process noise aligned with a push. The defaults here are the only ones (the daemon's
// settings reader and the experiment's options take their fallbacks from these structs).
#include <cstddef>
#include <memory>
#include <numbers>
#include <optional>

#include "vtloc/geometry/nearest_point.h"
#include "vtloc/geometry/pose.h"
#include "vtloc/mupf/filter_config.h"
#include "vtloc/mupf/mismatch_correction.h"
#include "vtloc/mupf/motion_model.h"
#include "vtloc/mupf/tactile_tracker.h"

namespace vtloc::mupf {

struct TrackingSetup {
  int particles = 300;
  /// Spread of the particles around the visual estimate (m, rad per axis).
  double start_position_sigma = 0.004;
  double start_rotation_sigma = 2.0 * std::numbers::pi / 180.0;
  /// Q per second, root frame [x y z (m²/s), rotation about x y z (rad²/s)]: the object slides
  /// on a table (root z up), so height, roll and pitch barely diffuse.
  geometry::Vector6 process_noise =
      (geometry::Vector6() << 1e-4, 1e-4, 1e-9, 1e-9, 1e-9, 1e-2).finished();
  /// During a pure translation of the hand (a push), the horizontal noise across the motion is
  /// this fraction of the noise along it: the fingertips hold the object sideways and contacts
  /// on the pushed face cannot observe a drift across it (README, "push-aligned noise").
  /// 1 = isotropic, as in the thesis.
  double push_cross_noise_ratio = 0.01;
  /// Seconds of recent input that decide whether the hand pushes and along which direction
  /// (TactileTrackerOptions::push_window).
  double push_window = 0.3;
  /// Consecutive contact sets a contact must persist over before it counts (a skin's single
  /// spurious readings stay out; TactileTrackerOptions::contact_persistence).
  int contact_persistence = 2;
  double resample_threshold = 0.5;  // resample when N_eff < threshold · N
  bool mean_estimate = true;        // the particles' weighted mean, or the Saha MAP
};

struct MatchingSetup {
  MismatchFrame frame = MismatchFrame::hand;  // an encoder offset moves with the hand
  double duration = 0.5;                      // s the hand holds still while matching
  std::size_t min_contacts = 2;               // a contact set with fewer points is not used
};

/// The tracking filter's configuration: `model`'s measurement model, seed and unscented
/// parameters, with the tracking's particles, process noise and resampling (no burn-in).
FilterConfig tracking_filter_config(FilterConfig model, const TrackingSetup& tracking);

/// Turn rate (rad/s) up to which a step of the hand counts as a translation (a push): measured
/// encoders always turn a little; the thesis rotation turns at 0.26 rad/s.
inline constexpr double kMaxPushTurnRate = 0.01;

/// Q per second for one step of the hand's motion `u`: `q` when the step turns faster than
/// kMaxPushTurnRate (or does not move horizontally); for a translation, the horizontal block q_x·(a
/// aᵀ) + ratio·q_x·(c cᵀ) with a the horizontal direction of the motion and c across it. Nullopt
/// means "use q".
std::optional<geometry::Matrix6> push_aligned_noise(const geometry::Vector6& q, double ratio,
                                                    const MotionInput& u);

/// The library's tactile tracker started around `start` (particles drawn from the model's
/// seed), corrected (with the auxiliary matching filter) or not.
TactileTracker make_tactile_tracker(const FilterConfig& model, const TrackingSetup& tracking,
                                    const MatchingSetup& matching,
                                    std::shared_ptr<const geometry::NearestPointBackend> backend,
                                    const geometry::Pose& start, bool corrected);

}  // namespace vtloc::mupf
