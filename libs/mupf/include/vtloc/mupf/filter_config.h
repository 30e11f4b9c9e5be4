#pragma once
// Every setting of the filter, with defaults that work for visual localisation of a ~0.2 m object
// from a ~0.5 cm-noise cloud. validate() throws std::invalid_argument naming the bad field.
#include <cstdint>
#include <string>

#include "vtloc/geometry/pose.h"
#include "vtloc/mupf/unscented_transform.h"

namespace vtloc::mupf {

enum class Modality { visual, tactile };
enum class MemoryMode {
  off,                 // weights use only the current measurement set
  static_object,       // weights use the last memory_window sets as they were taken
  motion_compensated,  // past sets are first moved by the known displacement since they were taken
};
enum class PriorRotation {
  thesis,  // Euler ZYX angles each uniform in ±π/2 (the thesis's prior)
  full,    // uniform on SO(3)
};

struct PriorConfig {
  geometry::Vector3 center = geometry::Vector3::Zero();  // m, root frame
  double radius = 0.4;                                   // m: position uniform in center ± radius
  PriorRotation rotation = PriorRotation::thesis;
  /// Per-particle initial covariance = kernel_scale² · (covariance of the prior), i.e. each
  /// particle is one kernel of a mixture that covers the prior. <= 0: use the Musso et al. optimal
  /// bandwidth h_opt(n = 6, N) (about 0.5 for 300 particles).
  double kernel_scale = 0.0;
};

struct ModalityNoise {
  double sigma = 0.005;  // m, per coordinate
  double outlier_probability =
      0.05;                      // mixture weight of the uniform outlier density (0 = Gaussian)
  double outlier_density = 1.0;  // per m³
};

struct FilterConfig {
  int particles = 300;
  std::uint64_t seed = 1;
  UnscentedParameters unscented{};  // α = 1, β = 2, κ = 0: λ = 0, all UT weights >= 0
  /// Process noise Q per second, diagonal [x y z (m²/s), rotation vector (rad²/s)].
  geometry::Vector6 process_noise =
      (geometry::Vector6() << 1e-5, 1e-5, 1e-5, 1e-4, 1e-4, 1e-4).finished();
  ModalityNoise visual{0.005, 0.05, 1.0};
  ModalityNoise tactile{0.003, 0.05, 1.0};
  /// Robust UKF update: points with residual > c·max(σ, median residual) have their variance
  /// scaled by (residual / that)². 0 disables.
  double robust_update_scale = 2.5;
  bool correction = true;  // false: prediction only (no UKF update, no likelihood)
  /// true: each particle's UKF proposal starts from its own carried covariance P + QΔt (van der
  /// Merwe's UPF). false: from QΔt only — the particle is a point sample, so the UKF approximates
  /// the optimal proposal p(x_k | x_{k-1}, y_k). Carried covariances grow without bound along
  /// unobservable directions (e.g. a few contacts on one face), which makes the proposal much
  /// wider than the transition and collapses the weights at every step; use false for tracking.
  bool carry_covariance = true;
  /// Resample when N_eff < resample_threshold · N (and the step count >= resample_min_step).
  double resample_threshold = 0.5;
  int resample_min_step = 0;
  /// During the first burn_in_steps steps the weights are reset to uniform after each step (the
  /// particles act as independent UKF optimisers while the measurement σ is being annealed).
  int burn_in_steps = 0;
  bool regularise = false;
  /// Compute the Saha MAP every step (O(N²) transition evaluations, pruned where negligible);
  /// when false map_estimate() is the particle with the largest weight.
  bool compute_map = true;  // Musso et al. kernel jitter after resampling
  MemoryMode memory = MemoryMode::off;
  int memory_window = 1;  // W >= 1 measurement sets, the current one included
  /// true (the thesis's MUPF): every set of the window multiplies into the weights at every step,
  /// so over its stay each set counts W times, a posterior tempered to the power W (sharper than
  /// Bayes's). false: every term of the window enters with exponent 1/W, so each set counts once
  /// in total (and a new set only 1/W at its first step).
  bool memory_tempering = true;
  double covariance_floor = 1e-12;  // smallest eigenvalue kept in per-particle covariances
  PriorConfig prior{};

  /// Throws std::invalid_argument("<field> must be ..., got <value>") for the first bad field.
  void validate() const;
  const ModalityNoise& noise(Modality m) const { return m == Modality::visual ? visual : tactile; }
};

const char* to_string(Modality m);
const char* to_string(MemoryMode m);
const char* to_string(PriorRotation r);

}  // namespace vtloc::mupf
