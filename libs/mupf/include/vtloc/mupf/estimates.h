#pragma once
// Point estimates from the weighted particle set.
#include <span>
#include <vector>

#include "vtloc/geometry/pose.h"
#include "vtloc/mupf/matrix_sqrt.h"

namespace vtloc::mupf {

/// The MAP estimate of Saha et al. (2009), thesis eq. (1.41), restricted to the particles:
///   i* = argmaxᵢ  log ℓ(y | xᵢ) + log Σⱼ w_prev,j φ(xᵢ | f(x_prev,j, u); QΔt)
/// computed in the log domain on the weighted set before resampling. `predicted_previous[j]` is
/// f(x_prev,j, u); `transition` is N(0, QΔt), factorised once by the caller; the likelihoods are
/// those already computed for the weights. Optionally returns every score. Parallel over i.
std::size_t saha_map_index(std::span<const geometry::Pose> states,
                           std::span<const double> log_likelihoods,
                           std::span<const geometry::Pose> predicted_previous,
                           std::span<const double> previous_weights, const Gaussian6& transition,
                           std::vector<double>* scores = nullptr);

/// Weighted mean on the manifold: Σ wᵢ tᵢ and the quaternion average (dominant eigenvector of
/// Σ wᵢ qᵢ qᵢᵀ, insensitive to the sign of each quaternion).
geometry::Pose weighted_mean(std::span<const geometry::Pose> states,
                             std::span<const double> weights);

/// Weighted covariance of the states in the tangent space at `mean` (xᵢ ⊖ mean).
geometry::Matrix6 weighted_covariance(std::span<const geometry::Pose> states,
                                      std::span<const double> weights, const geometry::Pose& mean);

}  // namespace vtloc::mupf
