#include "vtloc/mupf/resampling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vtloc::mupf {

double log_sum_exp(std::span<const double> a) {
  double hi = -std::numeric_limits<double>::infinity();
  for (double v : a)
    if (std::isfinite(v)) hi = std::max(hi, v);
  if (!std::isfinite(hi)) return -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (double v : a)
    if (std::isfinite(v)) sum += std::exp(v - hi);
  return hi + std::log(sum);
}

bool normalise_log_weights(std::span<const double> log_weights, std::vector<double>& weights) {
  weights.assign(log_weights.size(), 0.0);
  const double total = log_sum_exp(log_weights);
  if (!std::isfinite(total)) {
    std::fill(weights.begin(), weights.end(), 1.0 / static_cast<double>(weights.size()));
    return false;
  }
  for (std::size_t i = 0; i < log_weights.size(); ++i)
    weights[i] = std::isfinite(log_weights[i]) ? std::exp(log_weights[i] - total) : 0.0;
  return true;
}

double effective_sample_size(std::span<const double> weights) {
  double s = 0.0;
  for (double w : weights) s += w * w;
  return s > 0.0 ? 1.0 / s : 0.0;
}

std::vector<std::size_t> systematic_resample(std::span<const double> weights, double u) {
  const std::size_t n = weights.size();
  if (n == 0) return {};
  if (!(u >= 0.0 && u < 1.0))
    throw std::invalid_argument("systematic_resample: u must be in [0, 1)");
  double total = 0.0;
  for (double w : weights) {
    if (!(w >= 0.0) || !std::isfinite(w))
      throw std::invalid_argument("systematic_resample: weights must be finite and >= 0");
    total += w;
  }
  if (!(total > 0.0)) throw std::invalid_argument("systematic_resample: weights sum to zero");
  std::size_t last = n - 1;  // rounding may leave the last cumulative sum below 1: stop at the
  while (weights[last] == 0.0) --last;  // last particle that has weight
  std::vector<std::size_t> out(n);
  double cumulative = weights[0] / total;
  std::size_t i = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const double target = (u + static_cast<double>(j)) / static_cast<double>(n);
    while (target >= cumulative && i < last) cumulative += weights[++i] / total;
    out[j] = i;
  }
  return out;
}

}  // namespace vtloc::mupf
