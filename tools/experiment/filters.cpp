#include "filters.h"

namespace vtloc::experiment {

namespace {

mupf::PointFilter clone(const mupf::PointFilter& source, mupf::FilterConfig config) {
  mupf::PointFilter f(std::move(config), source.backend());
  f.initialise(source.core().particles());
  return f;
}

/// The thesis's UPF: predict with the fingertip input, correct with the contact points.
class StandardFilter final : public TrackingFilter {
 public:
  StandardFilter(const mupf::PointFilter& localised, mupf::FilterConfig config, FilterKind kind)
      : TrackingFilter(kind),
        filter_(clone(localised, std::move(config))),
        estimate_(localised.map_estimate()) {}
  void track(const std::vector<Vector3>& points, const mupf::MotionInput& input) override {
    last_points_ = points;
    mupf::PointStep s;
    s.points = points;
    s.modality = mupf::Modality::tactile;
    s.input = input;
    filter_.step(s);
    estimate_ = filter_.map_estimate();
  }
  Pose estimate() const override { return estimate_; }

 private:
  mupf::PointFilter filter_;
  Pose estimate_;
};

/// Same input, no correction: the particles are dead-reckoned with the fingertip displacement.
class PredictionOnlyFilter final : public TrackingFilter {
 public:
  PredictionOnlyFilter(const mupf::PointFilter& localised, mupf::FilterConfig config)
      : TrackingFilter(FilterKind::prediction_only),
        filter_(clone(localised,
                      [&] {
                        config.correction = false;
                        return config;
                      }())),
        estimate_(localised.map_estimate()) {}
  void track(const std::vector<Vector3>& points, const mupf::MotionInput& input) override {
    (void)points;
    last_points_.clear();
    mupf::PointStep s;  // no points: prediction only
    s.modality = mupf::Modality::tactile;
    s.input = input;
    filter_.step(s);
    estimate_ = filter_.map_estimate();
  }
  Pose estimate() const override { return estimate_; }

 private:
  mupf::PointFilter filter_;
  Pose estimate_;
};

/// The estimate of the visual localisation, frozen during touch (the lower bound).
class VisionOnlyFilter final : public TrackingFilter {
 public:
  explicit VisionOnlyFilter(const mupf::PointFilter& localised)
      : TrackingFilter(FilterKind::vision_only), estimate_(localised.map_estimate()) {}
  void track(const std::vector<Vector3>& points, const mupf::MotionInput&) override {
    last_points_ = points;
  }
  Pose estimate() const override { return estimate_; }

 private:
  Pose estimate_;
};

/// Visuo-tactile mismatch correction (thesis §6.3): an auxiliary filter tracks the object in the
/// kinematic frame of the contacts; after the matching cycles the offset between the visual and
/// the tactile estimate, M = T_tac^-1 T_vis, is held fixed in the object frame, and every raw
/// point p becomes T_tac,k M T_tac,k^-1 p before the main filter sees it. Unlike the thesis the
/// translation of M is kept.
class CorrectedFilter final : public TrackingFilter {
 public:
  CorrectedFilter(const mupf::PointFilter& localised, mupf::FilterConfig config)
      : TrackingFilter(FilterKind::corrected),
        main_(clone(localised, config)),
        aux_(clone(localised, config)),
        visual_(localised.map_estimate()),
        estimate_(localised.map_estimate()) {}

  void match(const std::vector<Vector3>& points) override {
    mupf::PointStep s;
    s.points = points;
    s.modality = mupf::Modality::tactile;
    s.input.dt = 0.01;
    aux_.step(s);
    offset_ = aux_.map_estimate().inverse() * visual_;
    matched_ = true;
  }

  void track(const std::vector<Vector3>& points, const mupf::MotionInput& input) override {
    std::vector<Vector3> corrected = points;
    if (matched_) {
      mupf::PointStep a;
      a.points = points;
      a.modality = mupf::Modality::tactile;
      a.input = input;
      aux_.step(a);
      const Pose tac = aux_.map_estimate();
      const Pose map = tac * offset_ * tac.inverse();
      for (auto& p : corrected) p = map.transform(p);
    }
    last_points_ = corrected;
    mupf::PointStep s;
    s.points = std::move(corrected);
    s.modality = mupf::Modality::tactile;
    s.input = input;
    main_.step(s);
    estimate_ = main_.map_estimate();
  }
  Pose estimate() const override { return estimate_; }

 private:
  mupf::PointFilter main_, aux_;
  Pose visual_, estimate_;
  Pose offset_;
  bool matched_ = false;
};

}  // namespace

std::unique_ptr<TrackingFilter> make_tracking_filter(FilterKind kind,
                                                     const mupf::PointFilter& localised,
                                                     const mupf::FilterConfig& config) {
  switch (kind) {
    case FilterKind::standard:
      return std::make_unique<StandardFilter>(localised, config, kind);
    case FilterKind::prediction_only:
      return std::make_unique<PredictionOnlyFilter>(localised, config);
    case FilterKind::vision_only:
      return std::make_unique<VisionOnlyFilter>(localised);
    case FilterKind::corrected:
      return std::make_unique<CorrectedFilter>(localised, config);
  }
  return nullptr;
}

}  // namespace vtloc::experiment
