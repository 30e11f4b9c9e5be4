#include "vtloc/mupf/linear_gaussian_model.h"

#include <stdexcept>

namespace vtloc::mupf {

geometry::Vector6 tangent_coordinates(const geometry::Pose& x) {
  geometry::Vector6 s;
  s << x.position, geometry::log_so3(x.orientation);
  return s;
}

LinearGaussianModel::LinearGaussianModel(Eigen::MatrixXd h, Eigen::VectorXd y, double variance)
    : h_(std::move(h)), y_(std::move(y)), variance_(variance) {
  if (h_.cols() != 6 || h_.rows() != y_.size() || y_.size() == 0)
    throw std::invalid_argument("linear-Gaussian model: H must be k x 6 with k = size of y >= 1");
  if (!(variance_ > 0.0))
    throw std::invalid_argument("linear-Gaussian model: variance must be > 0");
}

void LinearGaussianModel::predict(const geometry::Pose& x, Eigen::Ref<Eigen::VectorXd> out) const {
  out = h_ * tangent_coordinates(x);
}

void LinearGaussianModel::update_variances(const Eigen::VectorXd&,
                                           Eigen::Ref<Eigen::VectorXd> out) const {
  out.setConstant(variance_);
}

double LinearGaussianModel::log_likelihood(const Eigen::VectorXd& residual) const {
  return -0.5 * residual.squaredNorm() / variance_;
}

}  // namespace vtloc::mupf
