#include "vtloc/mupf/ukf_update.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <stdexcept>

#include "vtloc/mupf/matrix_sqrt.h"

namespace vtloc::mupf {

namespace {
using Matrix13 = Eigen::Matrix<double, 13, 13>;
using Vector13 = Eigen::Matrix<double, 13, 1>;
using Offsets = Eigen::Matrix<double, 6, 13>;
}  // namespace

PoseGaussian ukf_correct(const PoseGaussian& predicted, const MeasurementModel& model,
                         const UnscentedTransform& ut, UkfWorkspace& ws, UkfSolver solver,
                         double covariance_floor) {
  if (ut.dimension() != 6) throw std::logic_error("ukf_correct: the pose state needs n = 6");
  const Eigen::Index p = model.size();
  const Offsets x_dev = ut.pose_offsets(predicted.covariance);  // X̃ (sigma offsets have mean 0)
  std::array<geometry::Pose, 13> sigma;
  for (int j = 0; j < 13; ++j) sigma[j] = predicted.mean.oplus(x_dev.col(j));
  ws.y.resize(p, 13);
  model.predict_batch(sigma, ws.y);  // column j = h(χⱼ)
  const Eigen::Map<const Vector13> wm(ut.mean_weights().data());
  const Eigen::Map<const Vector13> wc(ut.cov_weights().data());
  const Eigen::VectorXd& y = model.measurement();
  ws.residual = y - ws.y.col(0);
  ws.variances.resize(p);
  model.update_variances(ws.residual, ws.variances);
  geometry::Vector6 dx;
  geometry::Matrix6 reduction;  // K Pyy Kᵀ = Pxy Kᵀ
  if (solver == UkfSolver::push_through) {
    // One pass over blocks of rows that stay in cache: ŷ, the innovation e = y − ŷ, the scaled
    // deviations V^(−1/2) Ỹ = V^(−1/2) (Y − ŷ 1ᵀ) and b = Ỹᵀ V⁻¹ e.
    constexpr Eigen::Index kRows = 96;
    using Block = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kRows, 1>;  // no heap
    ws.scaled.resize(p, 13);
    Vector13 b = Vector13::Zero();
    for (Eigen::Index r0 = 0; r0 < p; r0 += kRows) {
      const Eigen::Index nr = std::min(kRows, p - r0);
      const auto yb = ws.y.middleRows(r0, nr);
      const Block mean = yb * wm;
      const Block inv_sd = ws.variances.segment(r0, nr).cwiseSqrt().cwiseInverse();
      auto sb = ws.scaled.middleRows(r0, nr);
      sb.noalias() = inv_sd.asDiagonal() * (yb.colwise() - mean);
      const Block scaled_e = inv_sd.cwiseProduct(y.segment(r0, nr) - mean);
      b.noalias() += sb.transpose() * scaled_e;
    }
    Matrix13 g = Matrix13::Zero();
    g.selfadjointView<Eigen::Lower>().rankUpdate(ws.scaled.transpose());
    g = g.selfadjointView<Eigen::Lower>();                          // G = Ỹᵀ V⁻¹ Ỹ
    const Matrix13 m = Matrix13::Identity() + g * wc.asDiagonal();  // I + G D
    const Eigen::PartialPivLU<Matrix13> lu(m);
    const Offsets xd = x_dev * wc.asDiagonal();  // X̃ D
    dx = xd * lu.solve(b);
    // Pxy Kᵀ = X̃ D (I + G D)⁻¹ G D X̃ᵀ.
    reduction = xd * lu.solve(g * xd.transpose());
  } else {
    ws.y_mean.noalias() = ws.y * wm;
    ws.y.colwise() -= ws.y_mean;  // Ỹ
    ws.residual = y - ws.y_mean;  // innovation
    Eigen::MatrixXd pyy = ws.y * wc.asDiagonal() * ws.y.transpose();
    pyy.diagonal() += ws.variances;
    const Eigen::MatrixXd pxy = x_dev * wc.asDiagonal() * ws.y.transpose();
    const Eigen::MatrixXd k = pyy.transpose().partialPivLu().solve(pxy.transpose()).transpose();
    dx = k * ws.residual;
    reduction = k * pyy * k.transpose();
  }
  PoseGaussian out;
  out.mean = predicted.mean.oplus(dx);
  out.covariance = make_positive_definite(predicted.covariance - reduction, covariance_floor);
  return out;
}

}  // namespace vtloc::mupf
