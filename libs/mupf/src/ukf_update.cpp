#include "vtloc/mupf/ukf_update.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <array>
#include <stdexcept>

#include "ukf_moments.h"
#include "vtloc/geometry/simd.h"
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
    // One pass over the rows (ukf_moments.h): G = Ỹᵀ V⁻¹ Ỹ and b = Ỹᵀ V⁻¹ (y − ŷ).
    const ukf_kernel::MomentsInput in{ws.y.data(),
                                      static_cast<std::size_t>(ws.y.outerStride()),
                                      static_cast<std::size_t>(p),
                                      y.data(),
                                      ws.variances.data(),
                                      ut.mean_weights().data()};
    ukf_kernel::Moments moments;
    switch (geometry::simd_level()) {
      case geometry::SimdLevel::avx2:
        ukf_kernel::moments_avx2(in, moments);
        break;
      case geometry::SimdLevel::sse2:
        ukf_kernel::moments_sse2(in, moments);
        break;
      case geometry::SimdLevel::portable:
        ukf_kernel::moments_portable(in, moments);
        break;
    }
    const Matrix13 g =
        Eigen::Map<const Eigen::Matrix<double, 13, 13, Eigen::RowMajor>>(&moments.g[0][0]);
    const Eigen::Map<const Vector13> b(moments.b);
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
  ws.shift = dx;
  PoseGaussian out;
  out.mean = predicted.mean.oplus(dx);
  out.covariance = make_positive_definite(predicted.covariance - reduction, covariance_floor);
  return out;
}

}  // namespace vtloc::mupf
