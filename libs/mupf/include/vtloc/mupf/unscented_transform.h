#pragma once
// The scaled unscented transform (Julier, Wan & van der Merwe), on vectors and on the pose
// manifold. λ = α²(n + κ) − n and the weights are recomputed whenever α, κ or n change.
#include <Eigen/Core>
#include <vector>

#include "vtloc/geometry/pose.h"

namespace vtloc::mupf {

struct UnscentedParameters {
  double alpha = 1.0;  // spread; with κ = 0, α = 1 gives λ = 0 and all weights >= 0
  double beta = 2.0;   // prior knowledge of the distribution (2 is optimal for Gaussians)
  double kappa = 0.0;  // secondary scaling
};

class UnscentedTransform {
 public:
  explicit UnscentedTransform(int n = 6, UnscentedParameters params = {});

  void set_parameters(const UnscentedParameters& params);
  void set_dimension(int n);
  int dimension() const { return n_; }
  int sigma_count() const { return 2 * n_ + 1; }
  double lambda() const { return lambda_; }
  const UnscentedParameters& parameters() const { return params_; }
  /// Mean weights W^m and covariance weights W^c (2n + 1 each).
  const Eigen::VectorXd& mean_weights() const { return wm_; }
  const Eigen::VectorXd& cov_weights() const { return wc_; }

  /// Columns: x̄, x̄ + √(n+λ) Lᵢ, x̄ − √(n+λ) Lᵢ with L L ᵀ = P (Cholesky, eigen fallback).
  Eigen::MatrixXd sigma_points(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov) const;

  /// Tangent offsets (6 × 13) of the sigma points of a pose: column j is the δⱼ of χⱼ = x̄ ⊕ δⱼ.
  Eigen::Matrix<double, 6, 13> pose_offsets(const geometry::Matrix6& cov) const;

  /// Mean and covariance of the transformed columns Y (one column per sigma point).
  void statistics(const Eigen::MatrixXd& y, Eigen::VectorXd& mean, Eigen::MatrixXd& cov) const;

 private:
  void update();
  int n_;
  UnscentedParameters params_;
  double lambda_ = 0.0;
  Eigen::VectorXd wm_, wc_;
};

/// Weighted mean of poses on the manifold: arithmetic mean of positions and the quaternion
/// average (dominant eigenvector of Σ wᵢ qᵢ qᵢᵀ; weights may be negative as in the UT).
geometry::Pose mean_pose(const std::vector<geometry::Pose>& poses, const Eigen::VectorXd& weights);

}  // namespace vtloc::mupf
