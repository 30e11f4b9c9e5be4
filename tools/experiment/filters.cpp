#include "filters.h"

#include "vtloc/mupf/mismatch_correction.h"

namespace vtloc::experiment {

namespace {

mupf::PointFilter make_filter(const TrackingStart& start, mupf::FilterConfig config) {
  // Tracking: particles are point samples (see FilterConfig::carry_covariance).
  config.carry_covariance = false;
  mupf::PointFilter f(std::move(config), start.backend);
  f.initialise(start.particles);
  return f;
}

/// The reported estimate: the weighted mean (the MMSE estimate; along directions the contacts do
/// not observe it stays at the centre of the particle cloud) or the Saha MAP particle.
const Pose& estimate_of(const mupf::PointFilter& f, bool mean) {
  return mean ? f.mean_estimate() : f.map_estimate();
}

mupf::PointStep tactile_step(const std::vector<Vector3>& points, const mupf::MotionInput& input) {
  mupf::PointStep s;
  s.points = points;
  s.modality = mupf::Modality::tactile;
  s.input = input;
  return s;
}

/// The thesis's UPF: predict with the fingertip input, correct with the contact points.
class StandardFilter final : public TrackingFilter {
 public:
  explicit StandardFilter(const TrackingStart& start)
      : TrackingFilter(FilterKind::standard),
        filter_(make_filter(start, start.config)),
        estimate_(start.visual_estimate),
        mean_(start.mean_estimate) {}
  void track(const std::vector<Vector3>& points, const mupf::MotionInput& input) override {
    last_points_ = points;
    filter_.step(tactile_step(points, input));
    estimate_ = estimate_of(filter_, mean_);
  }
  Pose estimate() const override { return estimate_; }

 private:
  mupf::PointFilter filter_;
  Pose estimate_;
  bool mean_;
};

/// Same input, no correction: the particles are dead-reckoned with the fingertip displacement.
class PredictionOnlyFilter final : public TrackingFilter {
 public:
  explicit PredictionOnlyFilter(const TrackingStart& start)
      : TrackingFilter(FilterKind::prediction_only),
        filter_(make_filter(start,
                            [&] {
                              mupf::FilterConfig c = start.config;
                              c.correction = false;
                              return c;
                            }())),
        estimate_(start.visual_estimate),
        mean_(start.mean_estimate) {}
  void track(const std::vector<Vector3>&, const mupf::MotionInput& input) override {
    last_points_.clear();
    filter_.step(tactile_step({}, input));  // no points: prediction only
    estimate_ = estimate_of(filter_, mean_);
  }
  Pose estimate() const override { return estimate_; }

 private:
  mupf::PointFilter filter_;
  Pose estimate_;
  bool mean_;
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

 private:
  Pose estimate_;
};

/// Visuo-tactile mismatch correction (thesis §6.3, mupf::MismatchCorrection): an auxiliary
/// filter tracks the object in the kinematic frame of the raw contacts; after the matching
/// cycles the main filter sees the raw points corrected into the visual frame.
class CorrectedFilter final : public TrackingFilter {
 public:
  explicit CorrectedFilter(const TrackingStart& start)
      : TrackingFilter(FilterKind::corrected),
        main_(make_filter(start, start.config)),
        aux_(make_filter(start, start.config)),
        visual_(start.visual_estimate),
        estimate_(start.visual_estimate),
        mean_(start.mean_estimate) {}

  void match(const std::vector<Vector3>& points) override {
    mupf::MotionInput still;
    still.dt = 0.01;
    aux_.step(tactile_step(points, still));
    correction_ = mupf::MismatchCorrection(estimate_of(aux_, mean_), visual_);
  }

  std::optional<Pose> matched_correction() const override {
    if (!correction_.known()) return std::nullopt;
    return visual_ * estimate_of(aux_, mean_).inverse();
  }

  void track(const std::vector<Vector3>& points, const mupf::MotionInput& input) override {
    if (correction_.known()) {
      aux_.step(tactile_step(points, input));
      last_points_ = correction_.correct(points, estimate_of(aux_, mean_));
    } else {
      last_points_ = points;
    }
    main_.step(tactile_step(last_points_, input));
    estimate_ = estimate_of(main_, mean_);
  }
  Pose estimate() const override { return estimate_; }

 private:
  mupf::PointFilter main_, aux_;
  Pose visual_, estimate_;
  bool mean_;
  mupf::MismatchCorrection correction_;
};

}  // namespace

std::unique_ptr<TrackingFilter> make_tracking_filter(FilterKind kind, const TrackingStart& start) {
  switch (kind) {
    case FilterKind::standard:
      return std::make_unique<StandardFilter>(start);
    case FilterKind::prediction_only:
      return std::make_unique<PredictionOnlyFilter>(start);
    case FilterKind::vision_only:
      return std::make_unique<VisionOnlyFilter>(start);
    case FilterKind::corrected:
      return std::make_unique<CorrectedFilter>(start);
  }
  return nullptr;
}

}  // namespace vtloc::experiment
