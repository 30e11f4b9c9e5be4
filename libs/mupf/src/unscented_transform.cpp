#include "vtloc/mupf/unscented_transform.h"

#include <stdexcept>
#include <string>

#include "vtloc/mupf/estimates.h"
#include "vtloc/mupf/matrix_sqrt.h"

namespace vtloc::mupf {

UnscentedTransform::UnscentedTransform(int n, UnscentedParameters params) : n_(n), params_(params) {
  update();
}

void UnscentedTransform::set_parameters(const UnscentedParameters& params) {
  params_ = params;
  update();
}

void UnscentedTransform::set_dimension(int n) {
  n_ = n;
  update();
}

void UnscentedTransform::update() {
  if (n_ < 1)
    throw std::invalid_argument("unscented transform: dimension must be >= 1, got " +
                                std::to_string(n_));
  if (!(params_.alpha > 0.0))
    throw std::invalid_argument("unscented transform: alpha must be > 0, got " +
                                std::to_string(params_.alpha));
  lambda_ = params_.alpha * params_.alpha * (n_ + params_.kappa) - n_;
  const double scale = n_ + lambda_;
  if (!(scale > 0.0))
    throw std::invalid_argument(
        "unscented transform: n + lambda must be > 0 (alpha^2 (n + kappa) > 0)");
  const int s = 2 * n_ + 1;
  wm_ = Eigen::VectorXd::Constant(s, 0.5 / scale);
  wc_ = wm_;
  wm_[0] = lambda_ / scale;
  wc_[0] = lambda_ / scale + 1.0 - params_.alpha * params_.alpha + params_.beta;
}

Eigen::MatrixXd UnscentedTransform::sigma_points(const Eigen::VectorXd& mean,
                                                 const Eigen::MatrixXd& cov) const {
  if (mean.size() != n_ || cov.rows() != n_ || cov.cols() != n_)
    throw std::invalid_argument("unscented transform: mean/covariance size does not match n = " +
                                std::to_string(n_));
  const Eigen::MatrixXd l = robust_sqrt(Eigen::MatrixXd((n_ + lambda_) * cov));
  Eigen::MatrixXd x(n_, 2 * n_ + 1);
  x.col(0) = mean;
  for (int i = 0; i < n_; ++i) {
    x.col(1 + i) = mean + l.col(i);
    x.col(1 + n_ + i) = mean - l.col(i);
  }
  return x;
}

Eigen::Matrix<double, 6, 13> UnscentedTransform::pose_offsets(const geometry::Matrix6& cov) const {
  if (n_ != 6) throw std::logic_error("unscented transform: pose offsets need n = 6");
  const geometry::Matrix6 l = robust_sqrt(geometry::Matrix6((n_ + lambda_) * cov));
  Eigen::Matrix<double, 6, 13> d;
  d.col(0).setZero();
  d.middleCols<6>(1) = l;
  d.middleCols<6>(7) = -l;
  return d;
}

void UnscentedTransform::statistics(const Eigen::MatrixXd& y, Eigen::VectorXd& mean,
                                    Eigen::MatrixXd& cov) const {
  if (y.cols() != 2 * n_ + 1)
    throw std::invalid_argument("unscented transform: expected 2n + 1 transformed points");
  mean = y * wm_;
  const Eigen::MatrixXd dev = y.colwise() - mean;
  cov = dev * wc_.asDiagonal() * dev.transpose();
}

geometry::Pose mean_pose(const std::vector<geometry::Pose>& poses, const Eigen::VectorXd& weights) {
  if (static_cast<Eigen::Index>(poses.size()) != weights.size())
    throw std::invalid_argument("mean_pose: need as many weights as poses");
  return weighted_mean(poses, {weights.data(), poses.size()});
}

}  // namespace vtloc::mupf
