#pragma once
// What the filter needs from a measurement: the stacked measurement y, the prediction h(x) for a
// pose, per-component noise variances for the UKF update, and a (possibly robust) log-likelihood
// of the residual y − h(x) for the weights. The proximity model implements it for point sets; a
// linear-Gaussian model implements it for tests against the Kalman filter.
#include <Eigen/Core>
#include <span>
#include <stdexcept>
#include <string>

#include "vtloc/geometry/pose.h"

namespace vtloc::mupf {

class MeasurementModel {
 public:
  virtual ~MeasurementModel() = default;
  /// Dimension of y (3m for m points).
  virtual Eigen::Index size() const = 0;
  virtual const Eigen::VectorXd& measurement() const = 0;
  /// h(x), written to out (size()).
  virtual void predict(const geometry::Pose& x, Eigen::Ref<Eigen::VectorXd> out) const = 0;
  /// h(x) at several poses: column j of out (size() × poses.size()) is h(poses[j]). The default
  /// calls predict() pose by pose; models may order the work differently (the proximity model
  /// goes point by point, so the queries of one point at all poses hit neighbouring grid cells)
  /// but must give the same values as predict().
  virtual void predict_batch(std::span<const geometry::Pose> poses,
                             Eigen::Ref<Eigen::MatrixXd> out) const {
    check_batch_shape(poses.size(), out);
    for (std::size_t j = 0; j < poses.size(); ++j)
      predict(poses[j], out.col(static_cast<Eigen::Index>(j)));
  }
  /// Noise variance of every component of y used in the UKF update, given the residual
  /// y − h(x̄) at the prior mean (robust models inflate the variance of suspected outliers).
  virtual void update_variances(const Eigen::VectorXd& residual_at_mean,
                                Eigen::Ref<Eigen::VectorXd> out) const = 0;
  /// log ℓ(y | x) from the residual y − h(x) (up to a constant common to all particles).
  virtual double log_likelihood(const Eigen::VectorXd& residual) const = 0;

  /// log ℓ(y | x) evaluated at a pose (models may override with a faster path).
  virtual double log_likelihood_at(const geometry::Pose& x) const {
    Eigen::VectorXd h(size());
    predict(x, h);
    return log_likelihood(measurement() - h);
  }

 protected:
  /// Throws std::invalid_argument unless out is size() × pose_count.
  void check_batch_shape(std::size_t pose_count, const Eigen::Ref<Eigen::MatrixXd>& out) const {
    if (out.rows() != size() || out.cols() != static_cast<Eigen::Index>(pose_count))
      throw std::invalid_argument("predict_batch: output must be size() x poses (" +
                                  std::to_string(size()) + " x " + std::to_string(pose_count) +
                                  "), got " + std::to_string(out.rows()) + " x " +
                                  std::to_string(out.cols()));
  }
};

}  // namespace vtloc::mupf
