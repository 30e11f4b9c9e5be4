#pragma once
// Tactile tracking of an object that vision has localised (thesis §6.3): one point filter
// started around the visual estimate steps with each contact set and the known input, and
// reports its weighted mean or its Saha MAP. Optionally with the visuo-tactile mismatch
// correction: an auxiliary filter, started from the same particles, localises the object from the
// raw (kinematic) contacts while the hand holds still (match), and while tracking the raw contacts
// are corrected into the visual frame (MismatchCorrection) before they reach the main filter.
// Particles are point samples (FilterConfig::carry_covariance = false, see there).
#include <deque>
#include <memory>
#include <vector>

#include "vtloc/mupf/contact_persistence.h"
#include "vtloc/mupf/mismatch_correction.h"
#include "vtloc/mupf/point_filter.h"

namespace vtloc::mupf {

struct TactileTrackerOptions {
  /// The reported estimate (and the auxiliary pose the correction uses): the particles' weighted
  /// mean, which stays at the centre of the cloud along directions the contacts do not observe,
  /// or the Saha MAP particle (the thesis's), which jumps along them.
  bool mean_estimate = true;
  /// Run the auxiliary filter and correct the raw contacts once a mismatch has been matched.
  bool corrected = false;
  MismatchFrame mismatch_frame = MismatchFrame::hand;
  /// A step whose motion is a pure translation (a push) without its own Q gets the horizontal
  /// noise across the motion scaled by this ratio (push_aligned_noise, tracking_setup.h);
  /// 1 = the configured Q as it is.
  double push_cross_noise_ratio = 1.0;
  /// Whether the hand pushes, and along which direction, is judged from its motion over the
  /// last `push_window` seconds of input (0: the step's own): measured encoders quantise the
  /// wrist, so one 10 ms step's direction can be tens of degrees off the push's.
  double push_window = 0.3;
  /// Raw contacts count once they persisted over this many consecutive contact sets
  /// (ContactPersistence; 1 = at once; the library's assembly, TrackingSetup, uses 2).
  std::size_t contact_persistence = 1;
};

class TactileTracker {
 public:
  /// `particles` (e.g. particles_around(visual_estimate, ...)) start both filters; the reported
  /// estimate is `visual_estimate` until the first step.
  TactileTracker(FilterConfig config, std::shared_ptr<const geometry::NearestPointBackend> backend,
                 const geometry::Pose& visual_estimate, ParticleSet particles,
                 TactileTrackerOptions options = {});

  /// One matching cycle (hand still, touching): the raw contacts step only the auxiliary filter,
  /// and the mismatch is re-estimated from its estimate and the visual one. Throws
  /// std::logic_error when the tracker is not corrected.
  StepResult match(const std::vector<geometry::Vector3>& raw_contacts, const MotionInput& input);
  /// One tracking cycle. Empty contacts: prediction only. With a known mismatch (hand frame) the
  /// auxiliary filter first steps with the raw contacts, whose correction then follows its new
  /// estimate (the pose the raw points were measured against); the main filter steps with the
  /// corrected contacts.
  StepResult track(const std::vector<geometry::Vector3>& raw_contacts, const MotionInput& input);

  const geometry::Pose& estimate() const { return estimate_; }
  const geometry::Pose& visual_estimate() const { return visual_; }
  /// Contacts handed to the main filter by the last track() (after persistence and any
  /// correction).
  const std::vector<geometry::Vector3>& last_points() const { return last_points_; }
  const MismatchCorrection& correction() const { return correction_; }
  const TactileTrackerOptions& options() const { return options_; }
  const PointFilter& main() const { return main_; }
  const PointFilter& auxiliary() const { return aux_; }

 private:
  /// The input of the last push_window seconds, this step's included.
  MotionInput recent_motion(const MotionInput& input);
  const geometry::Pose& estimate_of(const PointFilter& f) const;

  TactileTrackerOptions options_;
  std::deque<MotionInput> recent_;
  ContactPersistence persistence_;
  PointFilter main_;
  PointFilter aux_;
  geometry::Pose visual_;
  geometry::Pose estimate_;
  MismatchCorrection correction_;
  std::vector<geometry::Vector3> last_points_;
};

}  // namespace vtloc::mupf
