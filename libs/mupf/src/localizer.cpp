#include "vtloc/mupf/localizer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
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
  PointFilter filter(cfg, backend);
  filter.initialise();
  LocalizationResult result;
  const int anneal = std::max(1, static_cast<int>(std::lround(o.anneal_fraction * o.steps)));
  // A cancelled call returns the filter's current estimates, unrefined.
  auto cancelled = [&] {
    if (!stop.stop_requested()) return false;
    result.cancelled = true;
    result.map = filter.map_estimate();
    result.unrefined_map = result.map;
    result.mean = filter.mean_estimate();
    result.steps = filter_steps;
    return true;
  };
  for (int k = 0; k < o.steps; ++k) {
    if (cancelled()) return result;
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
    result.steps_done = k + 1;
    if (progress) progress(k + 1, o.steps);
  }
  if (cancelled()) return result;
  result.map = filter.map_estimate();
  result.unrefined_map = result.map;
  result.mean = filter.mean_estimate();
  result.steps = filter_steps;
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
    auto refine = [&](const ProximityModel& with, geometry::Pose pose) {
      geometry::Vector6 d;
      d << 2.5e-5, 2.5e-5, 2.5e-5, 2e-4, 2e-4, 2e-4;  // about 5 mm and 0.8 degrees
      double best = with.log_likelihood_at(pose);
      for (int it = 0; it < o.refine_iterations && !stop.stop_requested(); ++it) {
        const PoseGaussian g = ukf_correct({pose, d.asDiagonal()}, with, local, ws);
        const double ll = with.log_likelihood_at(g.mean);
        if (ll > best) {
          best = ll;
          pose = g.mean;
          d *= 2.0;
        } else {
          d *= 0.25;
        }
      }
      return std::pair{pose, best};
    };
    const auto [refined, refined_ll] = refine(model, result.map);
    result.map = refined;
    double best = refined_ll;
    // Nearly symmetric objects (a bottle's yaw about its axis) can leave every particle in a
    // wrong basin that a rotation about one of the object's axes escapes: refine the estimate
    // turned about each axis by every multiple of 360°/k and keep the best fit, if better.
    for (int axis = 0; axis < 3 && o.rotation_hypotheses > 1 && !stop.stop_requested(); ++axis) {
      for (int i = 1; i < o.rotation_hypotheses; ++i) {
        const double angle = 2.0 * std::numbers::pi * i / o.rotation_hypotheses;
        geometry::Pose start = refined;
        start.orientation = (refined.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(
                                                       angle, geometry::Vector3::Unit(axis))))
                                .normalized();
        const auto [candidate, ll] = refine(model, start);
        if (ll > best + o.hypothesis_margin) {
          best = ll;
          result.map = candidate;
        }
      }
    }
    if (cancelled()) return result;
    // The last polish on the accurate backend, when one is given.
    if (o.refine_backend && o.refine_backend != backend) {
      const ProximityModel accurate(o.refine_backend, points, filter.noise(m), free_space);
      result.map = refine(accurate, result.map).first;
    }
  }
  if (cancelled()) return result;
  result.performance_index = filter.performance_index(all, result.map);
  return result;
}

}  // namespace vtloc::mupf
