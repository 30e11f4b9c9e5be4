#pragma once
// Weight normalisation in the log domain, effective sample size and systematic resampling.
#include <cstddef>
#include <span>
#include <vector>

namespace vtloc::mupf {

/// log Σ exp(aᵢ), exact for very negative aᵢ; −inf if all are −inf or the span is empty.
double log_sum_exp(std::span<const double> a);

/// Normalised weights wᵢ = exp(aᵢ − log Σ exp a) from log-weights. Non-finite log-weights (NaN,
/// +inf) are treated as −inf; if no weight is usable the result is uniform and false is returned.
bool normalise_log_weights(std::span<const double> log_weights, std::vector<double>& weights);

/// N_eff = 1 / Σ wᵢ² for normalised weights.
double effective_sample_size(std::span<const double> weights);

/// Systematic resampling: offsets u₀ + j/N with u₀ = u/N, u ∈ [0, 1); returns N ancestor indices.
/// Each index i is replicated ⌊N wᵢ⌋ or ⌈N wᵢ⌉ times. Robust to rounding (never indexes past the
/// end) and to weights that do not sum exactly to 1.
std::vector<std::size_t> systematic_resample(std::span<const double> weights, double u);

}  // namespace vtloc::mupf
