#include "vtloc/mupf/unscented_particle_filter.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "vtloc/mupf/estimates.h"
#include "vtloc/mupf/matrix_sqrt.h"
#include "vtloc/mupf/prior.h"
#include "vtloc/mupf/random.h"
#include "vtloc/mupf/regularisation.h"
#include "vtloc/mupf/resampling.h"
#include "vtloc/mupf/ukf_update.h"

namespace vtloc::mupf {
namespace {

constexpr std::uint64_t kResamplingSlot = std::uint64_t{1} << 33;

std::vector<double> log_weights_of(const ParticleSet& set) {
  std::vector<double> lw(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) lw[i] = set[i].log_weight;
  return lw;
}

}  // namespace

UnscentedParticleFilter::UnscentedParticleFilter(FilterConfig config)
    : config_(std::move(config)), ut_(6, config_.unscented) {
  config_.validate();
}

void UnscentedParticleFilter::initialise() {
  initialise(sample_prior(config_.prior, config_.particles, config_.seed));
}

void UnscentedParticleFilter::initialise(ParticleSet particles) {
  if (particles.empty()) throw std::invalid_argument("filter: initial particle set is empty");
  particles_ = std::move(particles);
  step_ = 0;
  std::vector<double> w;
  normalise_log_weights(log_weights_of(particles_), w);
  std::vector<geometry::Pose> states(particles_.size());
  for (std::size_t i = 0; i < states.size(); ++i) states[i] = particles_[i].state;
  mean_ = weighted_mean(states, w);
  map_ = particles_[0].state;
}

void UnscentedParticleFilter::retain(const std::vector<std::size_t>& indices) {
  if (indices.empty()) throw std::invalid_argument("filter: retain() needs at least one index");
  std::vector<bool> seen(particles_.size(), false);
  ParticleSet kept;
  kept.reserve(indices.size());
  for (const std::size_t i : indices) {
    if (i >= particles_.size() || seen[i])
      throw std::invalid_argument("filter: retain() index out of range or repeated");
    seen[i] = true;
    kept.push_back(particles_[i]);
  }
  std::vector<double> w;
  if (normalise_log_weights(log_weights_of(kept), w)) {
    for (std::size_t i = 0; i < kept.size(); ++i)
      kept[i].log_weight = w[i] > 0.0 ? std::log(w[i]) : -std::numeric_limits<double>::infinity();
  } else {
    for (auto& p : kept) p.log_weight = -std::log(static_cast<double>(kept.size()));
  }
  particles_ = std::move(kept);
}

std::vector<double> UnscentedParticleFilter::weights() const {
  std::vector<double> w;
  normalise_log_weights(log_weights_of(particles_), w);
  return w;
}

StepResult UnscentedParticleFilter::step(const MeasurementModel* update,
                                         std::span<const MeasurementModel* const> weight_models,
                                         const MotionInput& input,
                                         std::span<const double> exponents) {
  if (particles_.empty()) throw std::logic_error("filter: step() before initialise()");
  if (!exponents.empty() && exponents.size() != weight_models.size())
    throw std::invalid_argument("filter: one exponent per weight model, or none");
  if (!(input.dt >= 0.0) || !std::isfinite(input.dt))
    throw std::invalid_argument("filter: input dt must be finite and >= 0");
  ++step_;
  const std::size_t n = particles_.size();
  // QΔt, floored so that the transition density stays a proper (if narrow) Gaussian.
  geometry::Matrix6 q;
  if (input.process_noise) {
    const geometry::Matrix6& per_second = *input.process_noise;
    if (!per_second.allFinite() || (per_second - per_second.transpose()).cwiseAbs().maxCoeff() >
                                       1e-12 * per_second.cwiseAbs().maxCoeff())
      throw std::invalid_argument("filter: input process_noise must be finite and symmetric");
    q = per_second * input.dt;
    q.diagonal() = q.diagonal().cwiseMax(config_.covariance_floor);
  } else {
    const geometry::Vector6 q_diag =
        (config_.process_noise * input.dt).cwiseMax(config_.covariance_floor);
    q = q_diag.asDiagonal();
  }
  const Gaussian6 transition(q);  // factorised once per step

  std::vector<double> prev_weights;
  normalise_log_weights(log_weights_of(particles_), prev_weights);
  std::vector<geometry::Pose> predicted(n);
  for (std::size_t i = 0; i < n; ++i) predicted[i] = apply_motion(particles_[i].state, input);
  const geometry::Matrix6 transport = tangent_transport(input);  // carried P moves with the motion

  ParticleSet next(n);
  std::vector<double> log_lik(n, 0.0);
  const bool correct = update != nullptr && config_.correction;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const auto& range) {
    thread_local UkfWorkspace ws;
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      Rng rng(stream_seed(config_.seed, step_, i));
      const Particle& prev = particles_[i];
      Particle& out = next[i];
      const PoseGaussian prior{
          predicted[i],
          config_.carry_covariance
              ? geometry::Matrix6(transport * prev.covariance * transport.transpose() + q)
              : q};
      if (!correct) {
        out.state = prior.mean.oplus(transition.factor() * rng.normal6());
        out.covariance = prior.covariance;
        out.log_weight = prev.log_weight;
        continue;
      }
      const PoseGaussian post =
          ukf_correct(prior, *update, ut_, ws, UkfSolver::push_through, config_.covariance_floor);
      // The UKF's mean shift dx and P⁺ live in the tangent space at x⁻; draw there,
      // x = x⁻ ⊕ (dx + Lε), so that q and the transition density share one parameterisation.
      const Gaussian6 proposal(post.covariance);
      const geometry::Vector6 eps = rng.normal6();
      const geometry::Vector6 delta = ws.shift + proposal.factor() * eps;
      out.state = predicted[i].oplus(delta);
      out.covariance = post.covariance;
      double ll = 0.0;
      for (std::size_t j = 0; j < weight_models.size(); ++j)
        ll += (exponents.empty() ? 1.0 : exponents[j]) *
              weight_models[j]->log_likelihood_at(out.state);
      const double log_q = proposal.log_normaliser() - 0.5 * eps.squaredNorm();
      const double log_p = transition.log_density(delta);
      log_lik[i] = ll;
      out.log_weight = prev.log_weight + ll + log_p - log_q;
    }
  });

  StepResult result;
  result.step = step_;
  std::vector<double> lw = log_weights_of(next);
  std::vector<double> w;
  result.weights_valid = normalise_log_weights(lw, w);
  // Keep log-weights normalised (log Σ w = 0) so they never drift towards over/underflow.
  for (std::size_t i = 0; i < n; ++i)
    next[i].log_weight = w[i] > 0.0 ? std::log(w[i]) : -std::numeric_limits<double>::infinity();
  result.effective_sample_size = effective_sample_size(w);

  std::vector<geometry::Pose> states(n);
  for (std::size_t i = 0; i < n; ++i) states[i] = next[i].state;
  if (config_.compute_map && n > 1) {
    result.map_index = saha_map_index(states, log_lik, predicted, prev_weights, transition);
  } else {
    result.map_index = static_cast<std::size_t>(std::max_element(w.begin(), w.end()) - w.begin());
  }
  result.map_log_likelihood = log_lik[result.map_index];
  map_ = states[result.map_index];
  mean_ = weighted_mean(states, w);

  const bool burn_in = static_cast<int>(step_) <= config_.burn_in_steps;
  if (burn_in || !result.weights_valid) {
    const double uniform = -std::log(static_cast<double>(n));
    for (auto& p : next) p.log_weight = uniform;
  } else if (static_cast<int>(step_) >= config_.resample_min_step &&
             result.effective_sample_size < config_.resample_threshold * static_cast<double>(n)) {
    Rng rng(stream_seed(config_.seed, step_, kResamplingSlot));
    const std::vector<std::size_t> idx = systematic_resample(w, rng.uniform());
    ParticleSet resampled(n);
    const double uniform = -std::log(static_cast<double>(n));
    for (std::size_t j = 0; j < n; ++j) {
      resampled[j] = next[idx[j]];
      resampled[j].log_weight = uniform;
    }
    if (config_.regularise) regularise(next, w, resampled, config_.seed, step_);
    next = std::move(resampled);
    result.resampled = true;
  }
  particles_ = std::move(next);
  return result;
}

}  // namespace vtloc::mupf
