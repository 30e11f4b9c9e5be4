#pragma once
// The filters compared by the experiments. Every tracking filter is the library's tactile tracker
// (mupf::TactileTracker) started from the same particle set drawn around the visual estimate, as
// the thesis's companion filters started from copies of the main one; vision-only is the frozen
// visual estimate.
#include <memory>
#include <optional>
#include <vector>

#include "options.h"
#include "vtloc/mupf/motion_model.h"
#include "vtloc/mupf/point_filter.h"
#include "vtloc/mupf/tactile_tracker.h"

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

struct TrackingStart {
  mupf::ParticleSet particles;
  Pose visual_estimate;
  std::shared_ptr<const geometry::NearestPointBackend> backend;
  mupf::FilterConfig config;            // tactile settings of the tracking filters
  mupf::TactileTrackerOptions tracker;  // estimate (mean/MAP) and mismatch frame
};

std::unique_ptr<TrackingFilter> make_tracking_filter(FilterKind kind, const TrackingStart& start);

}  // namespace vtloc::experiment
