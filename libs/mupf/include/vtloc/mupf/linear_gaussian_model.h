#pragma once
// y = H·s(x) + v, v ~ N(0, σ²I), with s(x) = [position; log(rotation)] the tangent coordinates of x
// at the identity. Linear-Gaussian whenever the rotations stay small, so the UKF and the UPF can be
// checked against the closed-form Kalman filter.
#include "vtloc/mupf/measurement_model.h"

namespace vtloc::mupf {

/// Tangent coordinates [t; log R] of a pose at the identity.
geometry::Vector6 tangent_coordinates(const geometry::Pose& x);

class LinearGaussianModel final : public MeasurementModel {
 public:
  LinearGaussianModel(Eigen::MatrixXd h, Eigen::VectorXd y, double variance);

  Eigen::Index size() const override { return y_.size(); }
  const Eigen::VectorXd& measurement() const override { return y_; }
  void predict(const geometry::Pose& x, Eigen::Ref<Eigen::VectorXd> out) const override;
  void update_variances(const Eigen::VectorXd&, Eigen::Ref<Eigen::VectorXd> out) const override;
  double log_likelihood(const Eigen::VectorXd& residual) const override;

  const Eigen::MatrixXd& matrix() const { return h_; }
  double variance() const { return variance_; }

 private:
  Eigen::MatrixXd h_;
  Eigen::VectorXd y_;
  double variance_;
};

}  // namespace vtloc::mupf
