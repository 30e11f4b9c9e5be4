#pragma once
// Initial particle sets: position uniform in a cube, rotation from the thesis's Euler box or
// uniform on SO(3), each particle with a kernel covariance derived from the prior's covariance.
#include <cstdint>

#include "vtloc/mupf/filter_config.h"
#include "vtloc/mupf/particle.h"
#include "vtloc/mupf/random.h"

namespace vtloc::mupf {

/// Musso et al. optimal Gaussian-kernel bandwidth h = (4/(n+2))^(1/(n+4)) · N^(−1/(n+4)).
double musso_bandwidth(int n, int particles);

/// Diagonal covariance of the prior (position r²/3; rotation π²/12 per axis for the thesis box,
/// (π²/3 + 2)/3 for uniform SO(3)).
geometry::Matrix6 prior_covariance(const PriorConfig& prior);

/// Uniform random rotation (Shoemake's method via normalised 4D Gaussian).
Eigen::Quaterniond uniform_rotation(Rng& rng);

/// N particles with equal log-weights; particle i draws from stream (seed, 0, i).
ParticleSet sample_prior(const PriorConfig& prior, int particles, std::uint64_t seed);

/// N particles around `center` (e.g. a visual estimate that tracking starts from): tangent
/// offsets N(0, diag(σ_p², σ_p², σ_p², σ_r², σ_r², σ_r²)), each with that covariance and equal
/// log-weights; particle i draws from stream (seed, 0, i).
ParticleSet particles_around(const geometry::Pose& center, int count, double sigma_position,
                             double sigma_rotation, std::uint64_t seed);

}  // namespace vtloc::mupf
