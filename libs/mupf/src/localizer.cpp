#include "vtloc/mupf/localizer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "vtloc/mupf/preprocessing.h"
#include "vtloc/mupf/random.h"
#include "vtloc/mupf/ukf_update.h"

namespace vtloc::mupf {
namespace {

// A random subset of `count` points (partial Fisher-Yates from a seeded stream).
std::vector<geometry::Vector3> subset(const std::vector<geometry::Vector3>& pts, int count,
                                      Rng& rng) {
  const std::size_t n = pts.size();
  const std::size_t k = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(count, 1)));
  std::vector<std::size_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::vector<geometry::Vector3> out(k);
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = i + static_cast<std::size_t>(rng.uniform() * static_cast<double>(n - i));
    std::swap(idx[i], idx[std::min(j, n - 1)]);
    out[i] = pts[idx[i]];
  }
  return out;
}

}  // namespace

LocalizationResult localize(const FilterConfig& config,
                            std::shared_ptr<const geometry::NearestPointBackend> backend,
                            const std::vector<geometry::Vector3>& cloud,
                            const std::vector<geometry::Vector3>& contacts,
                            const LocalizerOptions& o, const ProgressFn& progress) {
  if (cloud.empty() && contacts.empty())
    throw std::invalid_argument("localize: no cloud points and no contact points");
  if (o.steps < 1) throw std::invalid_argument("localize: steps must be >= 1");
  const bool both = !cloud.empty() && !contacts.empty();
  const int filter_steps = o.steps * (both ? 2 : 1);
  FilterConfig cfg = config;
  // Q is given per "second"; the schedule's artificial time dt_k scales it from q_start to q_end.
  cfg.process_noise = o.q_end;
  cfg.burn_in_steps = static_cast<int>(std::lround(o.burn_in_fraction * filter_steps));
  cfg.resample_min_step = cfg.burn_in_steps + 1;
  cfg.memory = o.memory_window > 1 ? MemoryMode::static_object : MemoryMode::off;
  cfg.memory_window = std::max(o.memory_window, 1);
  PointFilter filter(cfg, backend);
  filter.initialise();
  LocalizationResult result;
  const int anneal = std::max(1, static_cast<int>(std::lround(o.anneal_fraction * o.steps)));
  for (int k = 0; k < o.steps; ++k) {
    const double f = std::min(1.0, static_cast<double>(k) / anneal);
    Rng rng(stream_seed(cfg.seed, 1u << 20, static_cast<std::uint64_t>(k)));
    // Ratio of the start to the end noise, per axis; one common time factor (geometric mean).
    double log_ratio = 0.0;
    for (int i = 0; i < 6; ++i) log_ratio += std::log(o.q_start[i] / o.q_end[i]) / 6.0;
    const double dt = std::exp((1.0 - f) * log_ratio);
    auto run = [&](const std::vector<geometry::Vector3>& pts, Modality m, int count) {
      PointStep s;
      s.points = subset(pts, count, rng);
      s.modality = m;
      s.input.dt = dt;
      if (m == Modality::visual) s.free_space = o.free_space;
      const double target = cfg.noise(m).sigma;
      s.sigma =
          std::exp((1.0 - f) * std::log(std::max(o.sigma_start, target)) + f * std::log(target));
      const StepResult r = filter.step(s);
      result.final_effective_sample_size = r.effective_sample_size;
    };
    if (!cloud.empty()) run(cloud, Modality::visual, o.points_per_step);
    if (!contacts.empty()) run(contacts, Modality::tactile, o.contacts_per_step);
    if (progress) progress(k + 1, o.steps);
  }
  result.map = filter.map_estimate();
  result.unrefined_map = result.map;
  result.mean = filter.mean_estimate();
  result.steps = filter_steps;
  std::vector<geometry::Vector3> all = cloud;
  all.insert(all.end(), contacts.begin(), contacts.end());
  if (o.refine_iterations > 0) {
    const Modality m = cloud.empty() ? Modality::tactile : Modality::visual;
    const ProximityModel model(
        backend,
        evenly_spaced_subset(all, static_cast<std::size_t>(std::max(o.refine_max_points, 1))),
        filter.noise(m));
    // Levenberg-Marquardt-like: the prior covariance is the trust region; a pass that lowers
    // the likelihood is rejected and the region shrinks, an accepted one widens it again.
    geometry::Vector6 d;
    d << 2.5e-5, 2.5e-5, 2.5e-5, 2e-4, 2e-4, 2e-4;  // about 5 mm and 0.8 degrees
    UkfWorkspace ws;
    // A tiny spread (α = 0.01, W₀ᶜ = 0) makes the UKF correction a Gauss-Newton step on the
    // linearised model, whose fixed point is the maximum-likelihood pose (the wide default spread
    // would average the surface curvature into ŷ and bias the fixed point).
    const double a = 0.01;
    const UnscentedTransform local(6, {a, 1.0 / (a * a) - 2.0 + a * a, 0.0});
    double best = model.log_likelihood_at(result.map);
    for (int it = 0; it < o.refine_iterations; ++it) {
      const PoseGaussian g = ukf_correct({result.map, d.asDiagonal()}, model, local, ws);
      const double ll = model.log_likelihood_at(g.mean);
      if (ll > best) {
        best = ll;
        result.map = g.mean;
        d *= 2.0;
      } else {
        d *= 0.25;
      }
    }
  }
  result.performance_index = filter.performance_index(all, result.map);
  return result;
}

}  // namespace vtloc::mupf
