#pragma once
// Square roots and Gaussian log densities of (possibly near-singular) covariance matrices.
#include <Eigen/Core>

#include "vtloc/geometry/pose.h"

namespace vtloc::mupf {

/// A lower-triangular-or-general factor L with L Lᵀ ≈ (A + Aᵀ)/2. Tries Cholesky (LLT) first; if A
/// is not positive definite, falls back to an eigen-decomposition with eigenvalues clamped at
/// `floor` (relative to the largest one, plus an absolute floor). Never returns NaN for finite A.
Eigen::MatrixXd robust_sqrt(const Eigen::MatrixXd& a, double relative_floor = 1e-12);
geometry::Matrix6 robust_sqrt(const geometry::Matrix6& a, double relative_floor = 1e-12);

/// Symmetrises A and raises its eigenvalues to at least `floor` if needed (keeps covariances PD).
geometry::Matrix6 make_positive_definite(const geometry::Matrix6& a, double floor);

/// log N(d; 0, Σ) for a fixed Σ, factorised once (Cholesky of a regularised Σ, log-det from it).
/// Used for the transition density (Σ = QΔt) over many evaluations per step.
class Gaussian6 {
 public:
  Gaussian6() = default;
  explicit Gaussian6(const geometry::Matrix6& covariance);
  /// log density of the tangent-space deviation d.
  double log_density(const geometry::Vector6& d) const;
  /// Squared Mahalanobis norm dᵀ Σ⁻¹ d.
  double mahalanobis2(const geometry::Vector6& d) const;
  double log_normaliser() const { return log_normaliser_; }
  const geometry::Matrix6& factor() const { return factor_; }

 private:
  geometry::Matrix6 factor_ = geometry::Matrix6::Identity();  // lower-triangular L, LLᵀ = Σ
  double log_normaliser_ = 0.0;                               // −½(6 log 2π + log det Σ)
};

}  // namespace vtloc::mupf
