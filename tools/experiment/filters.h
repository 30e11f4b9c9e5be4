#pragma once
// The filters compared by the experiments. Every tracking filter is the library's tactile tracker
// as mupf::make_tactile_tracker assembles it (the localizer daemon's tactile-on too), started
// from the same particle set drawn around the visual estimate, as the thesis's companion filters
// started from copies of the main one; vision-only is the frozen visual estimate.
#include <memory>
#include <optional>
#include <vector>

#include "options.h"
#include "vtloc/mupf/localization_setup.h"
#include "vtloc/mupf/motion_model.h"
#include "vtloc/mupf/point_filter.h"
#include "vtloc/mupf/tactile_tracker.h"
#include "vtloc/mupf/tracking_setup.h"

namespace vtloc::experiment {

using geometry::Pose;
using geometry::Vector3;

class TrackingFilter {
 public:
  virtual ~TrackingFilter() = default;
  FilterKind kind() const { return kind_; }
  /// One tactile step with the measured contact points and the known input since the last step.
  virtual void track(const std::vector<Vector3>& points, const mupf::MotionInput& input) = 0;
  /// Visuo-tactile matching cycle (hand still, touching); only the corrected filter uses it.
  virtual void match(const std::vector<Vector3>& points) { (void)points; }
  virtual Pose estimate() const = 0;
  /// Root-frame correction of the raw contacts found by the matching phase (corrected filter
  /// only): T_vis · T_tac⁻¹ at the end of matching.
  virtual std::optional<Pose> matched_correction() const { return std::nullopt; }
  /// Points handed to the filter in the last step (after any correction).
  virtual const std::vector<Vector3>& last_points() const = 0;

 protected:
  explicit TrackingFilter(FilterKind kind) : kind_(kind) {}

 private:
  FilterKind kind_;
};

/// What every tracking filter of a trial starts from: the library's one tracking assembly
/// (mupf::make_tactile_tracker) over the localisation's measurement model.
struct TrackingStart {
  Pose visual_estimate;
  std::shared_ptr<const geometry::NearestPointBackend> backend;
  mupf::FilterConfig model;
  mupf::TrackingSetup tracking;
  mupf::MatchingSetup matching;
};

/// The localisation of a trial (seeded), the library's assembly: the thesis cloud's noise for
/// vision and the library's tactile defaults for touch ([filter]), the thesis prior (a fixed
/// centre, not the cloud's centroid), every point of the clouds, --localize-steps.
mupf::LocalizationSetup localization_setup(const Options& options, std::uint64_t seed);

/// The tracking settings of the command line (process noise, push alignment, particles, ...).
mupf::TrackingSetup tracking_setup(const Options& options);

std::unique_ptr<TrackingFilter> make_tracking_filter(FilterKind kind, const TrackingStart& start);

}  // namespace vtloc::experiment
