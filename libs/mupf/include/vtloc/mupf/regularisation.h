#pragma once
// Regularisation after resampling (Musso, Oudjane & Le Gland): jitter every particle with the
// Gaussian kernel h_opt · L ε in the tangent space, where L Lᵀ is the weighted covariance of the
// set (computed on the manifold around the weighted mean, factor checked), and widen each
// particle's covariance by h_opt² L Lᵀ accordingly.
#include <cstdint>
#include <span>

#include "vtloc/mupf/particle.h"

namespace vtloc::mupf {

/// `weights` are the normalised pre-resampling weights of `before`; `after` are the resampled
/// particles, jittered in place. Particle i draws from stream (seed, step, 2³² + i).
void regularise(std::span<const Particle> before, std::span<const double> weights,
                std::span<Particle> after, std::uint64_t seed, std::uint64_t step);

}  // namespace vtloc::mupf
