#include "vtloc/mupf/localizer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <utility>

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

// Keeps the o.keep_particles particles with the highest likelihood of up to o.rank_points evenly
// spaced points at σ `sigma` (ties: the lower index), in their original order.
void keep_best(PointFilter& filter, const std::vector<geometry::Vector3>& points, Modality m,
               double sigma, const LocalizerOptions& o) {
  const ProximityModel model(
      filter.backend(),
      evenly_spaced_subset(points, static_cast<std::size_t>(std::max(o.rank_points, 1))),
      filter.noise(m, sigma), m == Modality::visual ? o.free_space : FreeSpace{});
  const ParticleSet& particles = filter.core().particles();
  std::vector<double> score(particles.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, particles.size()), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      score[i] = model.log_likelihood_at(particles[i].state);
      if (std::isnan(score[i])) score[i] = -std::numeric_limits<double>::infinity();
    }
  });
  std::vector<std::size_t> order(particles.size());
  std::iota(order.begin(), order.end(), 0);
  const auto keep = std::min(order.size(), static_cast<std::size_t>(o.keep_particles));
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(keep), order.end(),
                    [&](std::size_t a, std::size_t b) {
                      return score[a] != score[b] ? score[a] > score[b] : a < b;
                    });
  order.resize(keep);
  std::sort(order.begin(), order.end());
  filter.core().retain(order);
}

// Seconds since the last call (the first call starts the clock).
class LapClock {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

LocalizationResult localize(const FilterConfig& config,
                            std::shared_ptr<const geometry::NearestPointBackend> backend,
                            const std::vector<geometry::Vector3>& cloud,
                            const std::vector<geometry::Vector3>& contacts,
                            const LocalizerOptions& o, const ProgressFn& progress,
                            std::stop_token stop) {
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
  LapClock clock;
  const auto start = std::chrono::steady_clock::now();
  LocalizationResult result;
  auto finish = [&] {
    result.timings.total =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  PointFilter filter(cfg, backend);
  filter.initialise();
  const int anneal = std::max(1, static_cast<int>(std::lround(o.anneal_fraction * o.steps)));
  // A cancelled call returns the filter's current estimates, unrefined.
  auto cancelled = [&] {
    if (!stop.stop_requested()) return false;
    result.cancelled = true;
    result.map = filter.map_estimate();
    result.unrefined_map = result.map;
    result.mean = filter.mean_estimate();
    result.steps = filter_steps;
    finish();
    return true;
  };
  const int keep_step =
      o.keep_particles > 0 && o.keep_particles < cfg.particles
          ? std::max(1, static_cast<int>(std::lround(o.keep_after_fraction * o.steps)))
          : -1;
  for (int k = 0; k < o.steps; ++k) {
    if (cancelled()) return result;
    const double f = std::min(1.0, static_cast<double>(k) / anneal);
    Rng rng(stream_seed(cfg.seed, 1u << 20, static_cast<std::uint64_t>(k)));
    // Ratio of the start to the end noise, per axis; one common time factor (geometric mean).
    double log_ratio = 0.0;
    for (int i = 0; i < 6; ++i) log_ratio += std::log(o.q_start[i] / o.q_end[i]) / 6.0;
    const double dt = std::exp((1.0 - f) * log_ratio);
    // The annealed σ at schedule fraction f: geometric from sigma_start to the modality's σ.
    auto sigma_at = [&](double f, Modality m = Modality::visual) {
      const double target = cfg.noise(m).sigma;
      return std::exp((1.0 - f) * std::log(std::max(o.sigma_start, target)) + f * std::log(target));
    };
    auto run = [&](const std::vector<geometry::Vector3>& pts, Modality m, int count) {
      // Only the last step's MAP is read: the others skip the Saha search.
      const bool last = k + 1 == o.steps && (m == Modality::tactile || contacts.empty());
      filter.core().set_compute_map(config.compute_map && last);
      PointStep s;
      s.points = subset(pts, count, rng);
      s.modality = m;
      s.input.dt = dt;
      if (m == Modality::visual) s.free_space = o.free_space;
      s.sigma = sigma_at(f, m);
      const StepResult r = filter.step(s);
      result.final_effective_sample_size = r.effective_sample_size;
    };
    if (!cloud.empty()) run(cloud, Modality::visual, o.points_per_step);
    if (!contacts.empty()) run(contacts, Modality::tactile, o.contacts_per_step);
    if (k + 1 == keep_step) {
      const Modality m = cloud.empty() ? Modality::tactile : Modality::visual;
      keep_best(filter, cloud.empty() ? contacts : cloud, m, sigma_at(f, m), o);
    }
    result.steps_done = k + 1;
    if (progress) progress(k + 1, o.steps);
  }
  if (cancelled()) return result;
  result.map = filter.map_estimate();
  result.unrefined_map = result.map;
  result.mean = filter.mean_estimate();
  result.steps = filter_steps;
  result.timings.steps = clock.lap();
  std::vector<geometry::Vector3> all = cloud;
  all.insert(all.end(), contacts.begin(), contacts.end());
  if (o.refine_iterations > 0) {
    const Modality m = cloud.empty() ? Modality::tactile : Modality::visual;
    const std::vector<geometry::Vector3> points =
        evenly_spaced_subset(all, static_cast<std::size_t>(std::max(o.refine_max_points, 1)));
    const FreeSpace free_space = m == Modality::visual ? o.free_space : FreeSpace{};
    const ProximityModel model(backend, points, filter.noise(m), free_space);
    UkfWorkspace ws;
    // A tiny spread (α = 0.01, W₀ᶜ = 0) makes the UKF correction a Gauss-Newton step on the
    // linearised model, whose fixed point is the maximum-likelihood pose (the wide default spread
    // would average the surface curvature into ŷ and bias the fixed point).
    const double a = 0.01;
    const UnscentedTransform local(6, {a, 1.0 / (a * a) - 2.0 + a * a, 0.0});
    // Levenberg-Marquardt-like: the prior covariance is the trust region; a pass that lowers
    // the likelihood is rejected and the region shrinks, an accepted one widens it again.
    // Each pass checks the stop token (the hypotheses cost up to 3·(k−1) refinements).
    auto refine = [&](const ProximityModel& with, geometry::Pose pose, int iterations) {
      geometry::Vector6 d;
      d << 2.5e-5, 2.5e-5, 2.5e-5, 2e-4, 2e-4, 2e-4;  // about 5 mm and 0.8 degrees
      double best = with.log_likelihood_at(pose);
      for (int it = 0; it < iterations && !stop.stop_requested(); ++it) {
        const PoseGaussian g = ukf_correct({pose, d.asDiagonal()}, with, local, ws);
        const double ll = with.log_likelihood_at(g.mean);
        if (ll > best) {
          best = ll;
          pose = g.mean;
          d *= 2.0;
        } else {
          d *= 0.25;
          // Converged: the trust region is below a micrometre and a thousandth of a degree.
          if (d[0] < 1e-12 && d[3] < 1e-10) break;
        }
      }
      return std::pair{pose, best};
    };
    const auto [refined, refined_ll] = refine(model, result.map, o.refine_iterations);
    result.map = refined;
    double best = refined_ll;
    result.timings.refine = clock.lap();
    // Nearly symmetric objects (a bottle's yaw about its axis) can leave every particle in a
    // wrong basin that a rotation about one of the object's axes escapes: refine the estimate
    // turned about each axis by every multiple of 360°/k and keep the best fit, if better.
    // Each hypothesis is screened with hypothesis_iterations passes: fewer passes only lower a
    // hypothesis' likelihood, so screening can miss an escape but never invent one; the best
    // hypothesis that beats the estimate is refined to the end on all points.
    const int screen = o.hypothesis_iterations > 0 ? o.hypothesis_iterations : o.refine_iterations;
    // Screening on fewer points: the estimate's likelihood is taken on the same points.
    const bool subset_screen =
        o.hypothesis_points > 0 && static_cast<std::size_t>(o.hypothesis_points) < points.size();
    const std::optional<ProximityModel> screen_model =
        subset_screen
            ? std::optional<ProximityModel>(
                  std::in_place, backend,
                  evenly_spaced_subset(points, static_cast<std::size_t>(o.hypothesis_points)),
                  filter.noise(m), free_space)
            : std::nullopt;
    const ProximityModel& screener = subset_screen ? *screen_model : model;
    double hypothesis_best = subset_screen ? screener.log_likelihood_at(refined) : best;
    std::optional<geometry::Pose> winner;
    for (int axis = 0; axis < 3 && o.rotation_hypotheses > 1 && !stop.stop_requested(); ++axis) {
      for (int i = 1; i < o.rotation_hypotheses; ++i) {
        const double angle = 2.0 * std::numbers::pi * i / o.rotation_hypotheses;
        geometry::Pose start = refined;
        start.orientation = (refined.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(
                                                       angle, geometry::Vector3::Unit(axis))))
                                .normalized();
        const auto [candidate, ll] = refine(screener, start, screen);
        if (ll > hypothesis_best + o.hypothesis_margin) {
          hypothesis_best = ll;
          winner = candidate;
        }
      }
    }
    if (winner) {
      // The winner is refined on all points and must still beat the estimate there.
      const auto [polished, ll] = refine(model, *winner, o.refine_iterations);
      if (ll > best + o.hypothesis_margin || !subset_screen) result.map = polished;
    }
    result.timings.hypotheses = clock.lap();
    if (cancelled()) return result;
    // The last polish on the accurate backend, when one is given.
    if (o.refine_backend && o.refine_backend != backend) {
      const std::vector<geometry::Vector3> polish_points =
          o.polish_max_points > 0
              ? evenly_spaced_subset(all, static_cast<std::size_t>(o.polish_max_points))
              : points;
      const ProximityModel accurate(o.refine_backend, polish_points, filter.noise(m), free_space);
      result.map = refine(accurate, result.map,
                          o.polish_iterations > 0 ? o.polish_iterations : o.refine_iterations)
                       .first;
    }
    result.timings.polish = clock.lap();
  }
  if (cancelled()) return result;
  result.performance_index = filter.performance_index(all, result.map);
  return finish();
}

}  // namespace vtloc::mupf
