#include "filters.h"

namespace vtloc::experiment {

namespace {
constexpr std::size_t kAllPoints = 1000000;  // the largest max_points a daemon accepts
}  // namespace

namespace {

/// Standard (the thesis's UPF), prediction-only (no correction: dead reckoning with the fingertip
/// input) and corrected (visuo-tactile mismatch correction): the library's tracker.
class LibraryTracker final : public TrackingFilter {
 public:
  LibraryTracker(FilterKind kind, const TrackingStart& start)
      : TrackingFilter(kind), tracker_(make(kind, start)) {}

  void track(const std::vector<Vector3>& points, const mupf::MotionInput& input) override {
    tracker_.track(kind() == FilterKind::prediction_only ? std::vector<Vector3>{} : points, input);
  }
  void match(const std::vector<Vector3>& points) override {
    if (kind() != FilterKind::corrected) return;
    mupf::MotionInput still;
    still.dt = 0.01;
    tracker_.match(points, still);
  }
  std::optional<Pose> matched_correction() const override {
    if (!tracker_.correction().known()) return std::nullopt;
    return tracker_.correction().matched();
  }
  Pose estimate() const override { return tracker_.estimate(); }
  const std::vector<Vector3>& last_points() const override { return tracker_.last_points(); }

 private:
  static mupf::TactileTracker make(FilterKind kind, const TrackingStart& start) {
    mupf::FilterConfig model = start.model;
    if (kind == FilterKind::prediction_only) model.correction = false;
    return mupf::make_tactile_tracker(model, start.tracking, start.matching, start.backend,
                                      start.visual_estimate, kind == FilterKind::corrected);
  }
  mupf::TactileTracker tracker_;
};

/// The estimate of the visual localisation, frozen during touch (the lower bound).
class VisionOnlyFilter final : public TrackingFilter {
 public:
  explicit VisionOnlyFilter(const TrackingStart& start)
      : TrackingFilter(FilterKind::vision_only), estimate_(start.visual_estimate) {}
  void track(const std::vector<Vector3>& points, const mupf::MotionInput&) override {
    last_points_ = points;
  }
  Pose estimate() const override { return estimate_; }
  const std::vector<Vector3>& last_points() const override { return last_points_; }

 private:
  Pose estimate_;
  std::vector<Vector3> last_points_;
};

}  // namespace

mupf::LocalizationSetup localization_setup(const Options& options, std::uint64_t seed) {
  mupf::LocalizationSetup s;
  s.filter.particles = options.particles;
  s.filter.seed = seed;
  s.filter.visual.sigma = options.depth_camera ? 0.002 : 0.0055;
  if (options.tactile_outliers) s.filter.tactile.outlier_probability = *options.tactile_outliers;
  s.prior_center_from_data = false;
  s.preprocessing.max_points = kAllPoints;
  s.schedule.steps = options.localize_steps;
  return s;
}

mupf::TrackingSetup tracking_setup(const Options& options) {
  mupf::TrackingSetup t;
  t.particles = options.particles;
  const double small = 1e-9;  // planar: height, roll and pitch barely diffuse
  const double q_z = options.planar ? small : options.q_xy;
  const double q_tilt = options.planar ? small : options.q_yaw;
  t.process_noise << options.q_xy, options.q_xy, q_z, q_tilt, q_tilt, options.q_yaw;
  t.push_cross_noise_ratio = options.q_across;
  t.resample_threshold = options.resample_threshold;
  t.mean_estimate = options.mean_estimate;
  return t;
}

std::unique_ptr<TrackingFilter> make_tracking_filter(FilterKind kind, const TrackingStart& start) {
  if (kind == FilterKind::vision_only) return std::make_unique<VisionOnlyFilter>(start);
  return std::make_unique<LibraryTracker>(kind, start);
}

}  // namespace vtloc::experiment
