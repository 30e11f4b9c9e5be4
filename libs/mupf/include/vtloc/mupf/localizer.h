#pragma once
// Static localisation from one point cloud and/or a set of contact points, from a wide prior.
// The UKF proposal of each particle acts like a Gauss-Newton (ICP-like) step, so the cloud is
// presented several times in random subsets while the measurement σ is annealed from
// sigma_start down to the modality's σ and the artificial process noise shrinks with it. During
// the burn-in the weights are reset every step (the particles are independent local optimisers);
// afterwards the weights accumulate, with the memory window, and resampling concentrates the
// particles on the best basins. The result is the Saha MAP of the last step.
//
// Cancellation: localize() takes a std::stop_token and checks it before every step and before
// every refinement pass. A requested stop ends the call at the next check without an exception:
// the result has cancelled = true, steps_done the schedule steps completed, and map / mean are
// the filter's estimates at that point (not refined; a caller should normally discard them).
#include <functional>
#include <memory>
#include <stop_token>
#include <vector>

#include "vtloc/mupf/filter_config.h"
#include "vtloc/mupf/point_filter.h"

namespace vtloc::mupf {

struct LocalizerOptions {
  int steps = 30;                // filter steps over the same data
  int points_per_step = 40;      // random visual subset per step (all points if fewer)
  int contacts_per_step = 5;     // random tactile subset per step
  double sigma_start = 0.03;     // m, annealed geometrically to the modality's σ
  double anneal_fraction = 0.6;  // fraction of the steps over which σ and Q shrink
  double burn_in_fraction = 0.5;
  /// Artificial process noise per step at the start and at the end (tangent variances).
  geometry::Vector6 q_start =
      (geometry::Vector6() << 1e-4, 1e-4, 1e-4, 4e-3, 4e-3, 4e-3).finished();
  geometry::Vector6 q_end = (geometry::Vector6() << 1e-6, 1e-6, 1e-6, 1e-5, 1e-5, 1e-5).finished();
  int memory_window = 4;
  /// Coarse to fine: after round(keep_after_fraction · steps) steps only the keep_particles
  /// particles that best explain the data (likelihood of up to rank_points evenly spaced points
  /// at the step's σ) go on. 0 keeps them all.
  int keep_particles = 0;
  double keep_after_fraction = 0.25;
  int rank_points = 200;
  /// Final refinement of the MAP: iterated UKF corrections on all points, each from the best
  /// pose so far with a small covariance as trust region (damped Gauss-Newton); a pass is kept
  /// only if it raises the likelihood of all points. 0 disables.
  int refine_iterations = 15;
  int refine_max_points = 600;
  /// After the refinement, the estimate turned about each of its three axes by every multiple
  /// of 360°/rotation_hypotheses is refined too, and the best fit wins if its log-likelihood
  /// beats the estimate's by more than hypothesis_margin (escapes wrong basins of nearly
  /// symmetric objects). 0 or 1 disables.
  int rotation_hypotheses = 12;
  double hypothesis_margin = 1.0;
  /// Refinement passes of each hypothesis while they are compared (0: refine_iterations); the
  /// winner, if it is not the estimate, is then refined with refine_iterations.
  int hypothesis_iterations = 0;
  /// Points the screening uses (an evenly spaced subset of the refinement's; 0: all of them).
  int hypothesis_points = 0;
  /// Passes and points of the last polish on refine_backend (0: refine_iterations and
  /// refine_max_points).
  int polish_iterations = 0;
  int polish_max_points = 0;
  /// Backend of a last refinement pass after the hypotheses (e.g. the exact one when the filter
  /// runs on a grid); null: none beyond the filter's backend.
  std::shared_ptr<const geometry::NearestPointBackend> refine_backend;
  /// Optional free-space term for the visual points (camera position and signed distance).
  FreeSpace free_space;
};

/// Where a localisation's time went (wall seconds, steady clock).
struct LocalizationTimings {
  double steps = 0.0;       // the filter's schedule
  double refine = 0.0;      // refinement of the MAP
  double hypotheses = 0.0;  // the rotation hypotheses' refinements
  double polish = 0.0;      // the last pass on the refine backend
  double total = 0.0;
};

struct LocalizationResult {
  geometry::Pose map;
  geometry::Pose mean;
  geometry::Pose unrefined_map;    // the filter's MAP before the final refinement
  double performance_index = 0.0;  // mean point-to-surface distance of all points at the MAP
  int steps = 0;                   // filter steps of the whole schedule (2 per step with both)
  double final_effective_sample_size = 0.0;
  bool cancelled = false;  // the stop token was requested before the end (see the top)
  int steps_done = 0;      // schedule steps completed (options.steps when not cancelled)
  LocalizationTimings timings;
};

/// Progress callback: (step done, total steps).
using ProgressFn = std::function<void(int, int)>;

/// Uses config.particles, seed, prior, noise and robust settings; overrides process noise,
/// burn-in, resampling step and memory as the schedule requires. Throws on empty input.
/// `progress` is called after each schedule step; `stop` cancels (see the top of this file).
LocalizationResult localize(const FilterConfig& config,
                            std::shared_ptr<const geometry::NearestPointBackend> backend,
                            const std::vector<geometry::Vector3>& cloud,
                            const std::vector<geometry::Vector3>& contacts,
                            const LocalizerOptions& options = {}, const ProgressFn& progress = {},
                            std::stop_token stop = {});

}  // namespace vtloc::mupf
