#pragma once
// The UKF correction of one particle's predicted Gaussian (x⁻, P⁻) on the pose manifold.
// Sigma points χⱼ = x⁻ ⊕ δⱼ come from P⁻ (which already contains QΔt). With Ỹ the 3m × S deviations
// of h(χⱼ), D = diag(W^c) and the noise variances V (diagonal), Pyy = Ỹ D Ỹᵀ + V, and the
// push-through identity  Pxy Pyy⁻¹ = X̃ D (I + Ỹᵀ V⁻¹ Ỹ D)⁻¹ Ỹᵀ V⁻¹  needs only an S × S solve
// (S = 13), so a step costs O(m) per particle instead of O(m³).
#include <Eigen/Core>

#include "vtloc/mupf/measurement_model.h"
#include "vtloc/mupf/unscented_transform.h"

namespace vtloc::mupf {

struct PoseGaussian {
  geometry::Pose mean;
  geometry::Matrix6 covariance = geometry::Matrix6::Identity();
};

/// Reusable per-thread buffers (sized on first use; no allocation afterwards for equal sizes).
struct UkfWorkspace {
  Eigen::MatrixXd y;          // 3m × S predictions, then deviations
  Eigen::VectorXd y_mean;     // ŷ
  Eigen::VectorXd variances;  // V
  Eigen::VectorXd residual;   // y − h(x⁻)
  geometry::Vector6 shift;  // the last correction's K(y − ŷ), tangent at x⁻: x⁺ = x⁻ ⊕ shift
};

enum class UkfSolver { push_through, dense };

/// Posterior mean x⁺ = x⁻ ⊕ K(y − ŷ) and covariance P⁺ = P⁻ − K Pyy Kᵀ (symmetrised, with
/// eigenvalues floored at covariance_floor). `dense` forms and solves the 3m × 3m Pyy (tests).
PoseGaussian ukf_correct(const PoseGaussian& predicted, const MeasurementModel& model,
                         const UnscentedTransform& ut, UkfWorkspace& ws,
                         UkfSolver solver = UkfSolver::push_through,
                         double covariance_floor = 1e-14);

}  // namespace vtloc::mupf
