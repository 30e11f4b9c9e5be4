#include "vtloc/mupf/matrix_sqrt.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

namespace vtloc::mupf {
namespace {

template <typename M>
M sqrt_impl(const M& a, double relative_floor) {
  const M sym = 0.5 * (a + a.transpose());
  Eigen::LLT<M> llt(sym);
  if (llt.info() == Eigen::Success) {
    M l = llt.matrixL();
    if (l.allFinite()) return l;
  }
  Eigen::SelfAdjointEigenSolver<M> eig(sym);
  const double top = std::max(eig.eigenvalues().cwiseAbs().maxCoeff(), 1e-300);
  auto values = eig.eigenvalues().cwiseMax(relative_floor * top).cwiseSqrt();
  return eig.eigenvectors() * values.asDiagonal();
}

}  // namespace

Eigen::MatrixXd robust_sqrt(const Eigen::MatrixXd& a, double relative_floor) {
  return sqrt_impl(a, relative_floor);
}

geometry::Matrix6 robust_sqrt(const geometry::Matrix6& a, double relative_floor) {
  return sqrt_impl(a, relative_floor);
}

geometry::Matrix6 make_positive_definite(const geometry::Matrix6& a, double floor) {
  geometry::Matrix6 sym = 0.5 * (a + a.transpose());
  Eigen::LLT<geometry::Matrix6> llt(sym);
  if (llt.info() == Eigen::Success && sym.diagonal().minCoeff() >= floor) return sym;
  Eigen::SelfAdjointEigenSolver<geometry::Matrix6> eig(sym);
  const geometry::Vector6 values = eig.eigenvalues().cwiseMax(floor);
  return eig.eigenvectors() * values.asDiagonal() * eig.eigenvectors().transpose();
}

Gaussian6::Gaussian6(const geometry::Matrix6& covariance) {
  // A tiny diagonal load keeps e.g. a 1e-8 m² z variance factorisable without changing it
  // noticeably; the eigen fallback covers truly indefinite input.
  geometry::Matrix6 sym = 0.5 * (covariance + covariance.transpose());
  const double load = 1e-15 * std::max(sym.diagonal().maxCoeff(), 1e-300);
  sym.diagonal().array() += load;
  Eigen::LLT<geometry::Matrix6> llt(sym);
  if (llt.info() != Eigen::Success) {
    sym = make_positive_definite(sym, 1e-12 * std::max(sym.diagonal().maxCoeff(), 1e-300));
    llt.compute(sym);
  }
  factor_ = llt.matrixL();
  const double log_det = 2.0 * factor_.diagonal().array().log().sum();
  log_normaliser_ = -0.5 * (6.0 * std::log(2.0 * std::numbers::pi) + log_det);
}

double Gaussian6::mahalanobis2(const geometry::Vector6& d) const {
  const geometry::Vector6 z = factor_.triangularView<Eigen::Lower>().solve(d);
  return z.squaredNorm();
}

double Gaussian6::log_density(const geometry::Vector6& d) const {
  return log_normaliser_ - 0.5 * mahalanobis2(d);
}

}  // namespace vtloc::mupf
