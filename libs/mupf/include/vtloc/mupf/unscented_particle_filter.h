#pragma once
// The unscented particle filter on the pose manifold (thesis Algorithm 8, with the MUPF memory and
// the Saha MAP), independent of where measurements come from. One step:
//   predict   x⁻ᵢ = f(xᵢ, u), P⁻ᵢ = A Pᵢ Aᵀ + QΔt (A = tangent_transport(u): the carried
//             covariance turns with the motion)
//   propose   x⁺ᵢ = x⁻ᵢ ⊕ dxᵢ, P⁺ᵢ = UKF correction of (x⁻ᵢ, P⁻ᵢ) with the update model, both in
//             the tangent space at x⁻ᵢ; draw there: xᵢ = x⁻ᵢ ⊕ (dxᵢ + Lᵢε), Lᵢ Lᵢᵀ = P⁺ᵢ
//   weigh     log wᵢ += Σ log ℓ(y | xᵢ) + log φ(dxᵢ + Lᵢε; 0, QΔt) − log φ(Lᵢε; 0, P⁺ᵢ)
//             (transition and proposal in the same coordinates: no Jacobian ratio)
//   estimate  Saha MAP and weighted mean, on the weighted set
//   resample  systematic, when N_eff < threshold (optionally regularised)
// Particles run in parallel (TBB); particle i of step k draws from stream (seed, k, i), so results
// do not depend on the number of threads.
#include <span>
#include <vector>

#include "vtloc/mupf/filter_config.h"
#include "vtloc/mupf/measurement_model.h"
#include "vtloc/mupf/motion_model.h"
#include "vtloc/mupf/particle.h"
#include "vtloc/mupf/unscented_transform.h"

namespace vtloc::mupf {

struct StepResult {
  std::uint64_t step = 0;
  double effective_sample_size = 0.0;  // after weighting, before resampling
  bool resampled = false;
  bool weights_valid = true;  // false if every log-weight was −inf/NaN (weights reset to uniform)
  std::size_t map_index = 0;  // into the pre-resampling set
  double map_log_likelihood = 0.0;
};

class UnscentedParticleFilter {
 public:
  /// Validates the configuration (throws std::invalid_argument naming the field).
  explicit UnscentedParticleFilter(FilterConfig config);

  /// Particles from the configured prior (seeded by config.seed).
  void initialise();
  void initialise(ParticleSet particles);

  /// One filter step. `update` drives the UKF proposal; `weights` are the models whose
  /// log-likelihoods enter the weights (usually `update` plus memory sets). A null `update`
  /// means prediction only: particles are drawn from the transition density N(x⁻, QΔt), which
  /// is then also the proposal, so the weights are unchanged (and P grows by QΔt).
  /// `exponents`, if not empty, scales each weight model's log-likelihood (one per model).
  StepResult step(const MeasurementModel* update, std::span<const MeasurementModel* const> weights,
                  const MotionInput& input, std::span<const double> exponents = {});

  const ParticleSet& particles() const { return particles_; }
  /// Normalised weights of the current particles.
  std::vector<double> weights() const;
  /// The Saha MAP of the last step (before resampling); the best particle after initialisation.
  const geometry::Pose& map_estimate() const { return map_; }
  /// The weighted mean of the last step (before resampling).
  const geometry::Pose& mean_estimate() const { return mean_; }
  std::uint64_t step_count() const { return step_; }
  const FilterConfig& config() const { return config_; }
  const UnscentedTransform& unscented() const { return ut_; }
  /// Change α, β, κ (λ and the weights are recomputed).
  void set_unscented(const UnscentedParameters& p) { ut_.set_parameters(p); }
  /// Switch the Saha MAP (config().compute_map) for the next steps: a caller that reads the
  /// estimate only after its last step skips the O(N²) search on the others.
  void set_compute_map(bool on) { config_.compute_map = on; }
  /// Keep only the particles at `indices` (distinct, in range; in that order), with their
  /// weights renormalised; the step count and the random streams go on. Throws
  /// std::invalid_argument on an empty, repeated or out-of-range index list.
  void retain(const std::vector<std::size_t>& indices);

 private:
  FilterConfig config_;
  UnscentedTransform ut_;
  ParticleSet particles_;
  std::uint64_t step_ = 0;
  geometry::Pose map_, mean_;
};

}  // namespace vtloc::mupf
