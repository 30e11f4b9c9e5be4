#include "vtloc/mupf/estimates.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vtloc::mupf {

std::size_t saha_map_index(std::span<const geometry::Pose> states,
                           std::span<const double> log_likelihoods,
                           std::span<const geometry::Pose> predicted_previous,
                           std::span<const double> previous_weights, const Gaussian6& transition,
                           std::vector<double>* scores) {
  const std::size_t n = states.size();
  if (n == 0 || log_likelihoods.size() != n ||
      predicted_previous.size() != previous_weights.size() || predicted_previous.empty())
    throw std::invalid_argument("saha_map_index: inconsistent sizes");
  std::vector<double> log_w(previous_weights.size());
  for (std::size_t j = 0; j < log_w.size(); ++j)
    log_w[j] = previous_weights[j] > 0.0 ? std::log(previous_weights[j])
                                         : -std::numeric_limits<double>::infinity();
  // Cheap lower bound of the Mahalanobis norm from the position part alone: |Δt|² / λmax(Q_t).
  const geometry::Matrix3 qt = transition.factor().topLeftCorner<3, 3>() *
                               transition.factor().topLeftCorner<3, 3>().transpose();
  const double inv_lmax = 1.0 / std::max(qt.diagonal().maxCoeff() * 3.0, 1e-300);  // λmax ≤ trace
  constexpr double kNegligible = 45.0;  // terms below e^−45 of the running maximum are skipped
  std::vector<double> score(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      // Online log-sum-exp over j: keep the running maximum and the sum scaled by it. Start with
      // j = i (the particle's own predecessor, usually the dominant term) so pruning bites early.
      double hi = -std::numeric_limits<double>::infinity(), sum = 0.0;
      const std::size_t m = log_w.size();
      for (std::size_t jj = 0; jj < m; ++jj) {
        const std::size_t j = (i + jj) % m;
        if (!std::isfinite(log_w[j])) continue;
        const double bound =
            log_w[j] -
            0.5 * (states[i].position - predicted_previous[j].position).squaredNorm() * inv_lmax;
        if (bound < hi - kNegligible) continue;
        const double a =
            log_w[j] - 0.5 * transition.mahalanobis2(states[i].ominus(predicted_previous[j]));
        if (a > hi) {
          sum = sum * std::exp(hi - a) + 1.0;
          hi = a;
        } else {
          sum += std::exp(a - hi);
        }
      }
      const double prior = std::isfinite(hi) ? hi + std::log(sum) + transition.log_normaliser()
                                             : -std::numeric_limits<double>::infinity();
      score[i] = log_likelihoods[i] + prior;
      if (std::isnan(score[i])) score[i] = -std::numeric_limits<double>::infinity();
    }
  });
  // Deterministic tie-break: the lowest index among equal scores.
  std::size_t best = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (score[i] > score[best]) best = i;
  if (scores) *scores = std::move(score);
  return best;
}

geometry::Pose weighted_mean(std::span<const geometry::Pose> states,
                             std::span<const double> weights) {
  if (states.empty() || states.size() != weights.size())
    throw std::invalid_argument("weighted_mean: need as many weights as states (and at least one)");
  geometry::Pose out;
  out.position.setZero();
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  double total = 0.0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    out.position += weights[i] * states[i].position;
    const Eigen::Vector4d q = states[i].orientation.coeffs();
    m += weights[i] * q * q.transpose();
    total += weights[i];
  }
  if (!(std::abs(total) > 0.0)) throw std::invalid_argument("weighted_mean: weights sum to zero");
  out.position /= total;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(m);
  const Eigen::Vector4d v = eig.eigenvectors().col(3);
  out.orientation = Eigen::Quaterniond(v[3], v[0], v[1], v[2]).normalized();
  return out;
}

geometry::Matrix6 weighted_covariance(std::span<const geometry::Pose> states,
                                      std::span<const double> weights, const geometry::Pose& mean) {
  geometry::Matrix6 c = geometry::Matrix6::Zero();
  for (std::size_t i = 0; i < states.size(); ++i) {
    const geometry::Vector6 d = states[i].ominus(mean);
    c += weights[i] * d * d.transpose();
  }
  return c;
}

}  // namespace vtloc::mupf
