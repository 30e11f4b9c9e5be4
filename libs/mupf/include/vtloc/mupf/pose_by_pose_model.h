#pragma once
// A measurement model that forwards everything to another one but keeps MeasurementModel's
// default predict_batch (one predict() pass over all points per pose): the reference against
// which a model's own batched prediction is tested and benchmarked.
#include "vtloc/mupf/measurement_model.h"

namespace vtloc::mupf {

class PoseByPoseModel final : public MeasurementModel {
 public:
  /// `inner` must outlive this wrapper.
  explicit PoseByPoseModel(const MeasurementModel& inner) : inner_(inner) {}
  Eigen::Index size() const override { return inner_.size(); }
  const Eigen::VectorXd& measurement() const override { return inner_.measurement(); }
  void predict(const geometry::Pose& x, Eigen::Ref<Eigen::VectorXd> out) const override {
    inner_.predict(x, out);
  }
  void update_variances(const Eigen::VectorXd& residual,
                        Eigen::Ref<Eigen::VectorXd> out) const override {
    inner_.update_variances(residual, out);
  }
  double log_likelihood(const Eigen::VectorXd& residual) const override {
    return inner_.log_likelihood(residual);
  }
  double log_likelihood_at(const geometry::Pose& x) const override {
    return inner_.log_likelihood_at(x);
  }

 private:
  const MeasurementModel& inner_;
};

}  // namespace vtloc::mupf
