#include "vtloc/mupf/regularisation.h"

#include <vector>

#include "vtloc/mupf/estimates.h"
#include "vtloc/mupf/matrix_sqrt.h"
#include "vtloc/mupf/prior.h"
#include "vtloc/mupf/random.h"

namespace vtloc::mupf {

void regularise(std::span<const Particle> before, std::span<const double> weights,
                std::span<Particle> after, std::uint64_t seed, std::uint64_t step) {
  if (before.empty() || after.empty()) return;
  std::vector<geometry::Pose> states(before.size());
  for (std::size_t i = 0; i < before.size(); ++i) states[i] = before[i].state;
  const geometry::Pose mean = weighted_mean(states, weights);
  const geometry::Matrix6 cov = weighted_covariance(states, weights, mean);
  const geometry::Matrix6 l = robust_sqrt(make_positive_definite(cov, 1e-14));
  const double h = musso_bandwidth(6, static_cast<int>(after.size()));
  const geometry::Matrix6 widen = h * h * l * l.transpose();
  for (std::size_t i = 0; i < after.size(); ++i) {
    // Stream slot offset by 2^32 so it never coincides with the proposal draws of the same step.
    Rng rng(stream_seed(seed, step, (std::uint64_t{1} << 32) + i));
    after[i].state = after[i].state.oplus(h * l * rng.normal6());
    after[i].covariance += widen;
  }
}

}  // namespace vtloc::mupf
