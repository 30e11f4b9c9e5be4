#include "vtloc/mupf/proximity_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "vtloc/geometry/grid_backend.h"
#include "vtloc/mupf/free_space.h"

namespace vtloc::mupf {
namespace {

// Per-thread scratch so the hot loop allocates nothing once warmed up.
struct Scratch {
  std::vector<geometry::Vector3> queries;
  std::vector<geometry::ClosestPoint> results;
  std::vector<double> norms;
  std::vector<double> sorted;
  std::vector<geometry::Matrix3> rotations;  // predict_batch: R and Rᵀ of every pose
  std::vector<geometry::Matrix3> transposed;
};
Scratch& scratch(std::size_t m) {
  thread_local Scratch s;
  if (s.queries.size() < m) {
    s.queries.resize(m);
    s.results.resize(m);
    s.norms.resize(m);
    s.sorted.resize(m);
  }
  return s;
}

}  // namespace

ProximityModel::ProximityModel(std::shared_ptr<const geometry::NearestPointBackend> backend,
                               std::vector<geometry::Vector3> points, ProximityNoise noise,
                               FreeSpace free_space)
    : backend_(std::move(backend)),
      points_(std::move(points)),
      noise_(noise),
      free_space_(std::move(free_space)) {
  if (!backend_) throw std::invalid_argument("proximity model: no nearest-point backend");
  grid_ = dynamic_cast<const geometry::GridBackend*>(backend_.get());
  if (points_.empty()) throw std::invalid_argument("proximity model: needs at least one point");
  if (!(noise_.sigma > 0.0) || !std::isfinite(noise_.sigma))
    throw std::invalid_argument("proximity model: sigma must be > 0, got " +
                                std::to_string(noise_.sigma));
  if (!(noise_.outlier_probability >= 0.0 && noise_.outlier_probability < 1.0))
    throw std::invalid_argument("proximity model: outlier_probability must be in [0, 1)");
  if (noise_.outlier_probability > 0.0 && !(noise_.outlier_density > 0.0))
    throw std::invalid_argument("proximity model: outlier_density must be > 0");
  y_.resize(3 * static_cast<Eigen::Index>(points_.size()));
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!points_[i].allFinite())
      throw std::invalid_argument("proximity model: point " + std::to_string(i) + " is not finite");
    y_.segment<3>(3 * static_cast<Eigen::Index>(i)) = points_[i];
  }
  if (free_space_) {
    for (const auto& p : points_) {
      const geometry::Vector3 ray = free_space_.viewpoint - p;
      const double len = ray.norm();
      if (len > 2.0 * free_space_.offset) probes_.push_back(p + ray * (free_space_.offset / len));
    }
  }
  const double var = noise_.sigma * noise_.sigma;
  log_inlier_norm_ =
      std::log1p(-noise_.outlier_probability) - 1.5 * std::log(2.0 * std::numbers::pi * var);
  log_outlier_ = noise_.outlier_probability > 0.0
                     ? std::log(noise_.outlier_probability * noise_.outlier_density)
                     : -std::numeric_limits<double>::infinity();
}

void ProximityModel::predict(const geometry::Pose& x, Eigen::Ref<Eigen::VectorXd> out) const {
  if (grid_) {
    grid_->closest_from_poses({&x, 1}, points_, out.data(), static_cast<std::size_t>(size()),
                              nullptr, 0);
    return;
  }
  const std::size_t m = points_.size();
  Scratch& s = scratch(m);
  const geometry::Matrix3 r = x.rotation();
  const geometry::Matrix3 rt = r.transpose();
  for (std::size_t i = 0; i < m; ++i) s.queries[i] = rt * (points_[i] - x.position);
  backend_->closest_batch({s.queries.data(), m}, {s.results.data(), m});
  for (std::size_t i = 0; i < m; ++i)
    out.segment<3>(3 * static_cast<Eigen::Index>(i)) = r * s.results[i].point + x.position;
}

void ProximityModel::predict_batch(std::span<const geometry::Pose> poses,
                                   Eigen::Ref<Eigen::MatrixXd> out) const {
  check_batch_shape(poses.size(), out);
  const std::size_t m = points_.size(), k = poses.size();
  if (k == 0) return;
  if (grid_) {  // the same kernel as predict(), so the same values
    grid_->closest_from_poses(poses, points_, out.data(),
                              static_cast<std::size_t>(out.outerStride()), nullptr, 0);
    return;
  }
  // Point-major: the k queries of one point are adjacent, so at nearby poses (sigma points) they
  // fall into the same or neighbouring grid cells and are answered from cache. Blocks of points
  // keep the query and result buffers small. Every value is computed by the same expressions as
  // in predict(), so the results are bitwise equal to k calls of predict().
  constexpr std::size_t kBlockQueries = 416;  // 32 points × 13 sigma points
  const std::size_t block = std::max<std::size_t>(1, kBlockQueries / k);
  Scratch& s = scratch(std::max(m, block * k));
  s.rotations.resize(k);
  s.transposed.resize(k);
  for (std::size_t j = 0; j < k; ++j) {
    s.rotations[j] = poses[j].rotation();
    s.transposed[j] = s.rotations[j].transpose();
  }
  for (std::size_t first = 0; first < m; first += block) {
    const std::size_t count = std::min(block, m - first);
    for (std::size_t i = 0; i < count; ++i) {
      const geometry::Vector3& p = points_[first + i];
      for (std::size_t j = 0; j < k; ++j)
        s.queries[i * k + j] = s.transposed[j] * (p - poses[j].position);
    }
    backend_->closest_batch({s.queries.data(), count * k}, {s.results.data(), count * k});
    for (std::size_t i = 0; i < count; ++i) {
      const Eigen::Index row = 3 * static_cast<Eigen::Index>(first + i);
      for (std::size_t j = 0; j < k; ++j)
        out.col(static_cast<Eigen::Index>(j)).segment<3>(row) =
            s.rotations[j] * s.results[i * k + j].point + poses[j].position;
    }
  }
}

void ProximityModel::update_variances(const Eigen::VectorXd& residual,
                                      Eigen::Ref<Eigen::VectorXd> out) const {
  const double var = noise_.sigma * noise_.sigma;
  out.setConstant(var);
  if (noise_.robust_update_scale <= 0.0) return;
  const std::size_t m = points_.size();
  Scratch& s = scratch(m);
  for (std::size_t i = 0; i < m; ++i)
    s.norms[i] = residual.segment<3>(3 * static_cast<Eigen::Index>(i)).norm();
  std::vector<double>& tmp = s.norms;
  // Median residual sets the scale, so a far-away particle (all residuals large) still moves.
  std::vector<double>& sorted = s.sorted;
  std::copy(tmp.begin(), tmp.begin() + static_cast<std::ptrdiff_t>(m), sorted.begin());
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(m / 2),
                   sorted.begin() + static_cast<std::ptrdiff_t>(m));
  const double scale = noise_.robust_update_scale * std::max(noise_.sigma, sorted[m / 2]);
  for (std::size_t i = 0; i < m; ++i) {
    if (tmp[i] > scale) {
      const double f = tmp[i] / scale;
      out.segment<3>(3 * static_cast<Eigen::Index>(i)).setConstant(var * f * f);
    }
  }
}

double ProximityModel::log_likelihood_from_squared(const double* d2, std::size_t count) const {
  const double inv2var = 0.5 / (noise_.sigma * noise_.sigma);
  double sum = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const double a = log_inlier_norm_ - d2[i] * inv2var;
    if (noise_.outlier_probability > 0.0) {
      // log(e^a + e^b) without overflow.
      const double hi = std::max(a, log_outlier_), lo = std::min(a, log_outlier_);
      sum += hi + std::log1p(std::exp(lo - hi));
    } else {
      sum += a;
    }
  }
  return sum;
}

double ProximityModel::log_likelihood(const Eigen::VectorXd& residual) const {
  const std::size_t m = points_.size();
  Scratch& s = scratch(m);
  for (std::size_t i = 0; i < m; ++i)
    s.norms[i] = residual.segment<3>(3 * static_cast<Eigen::Index>(i)).squaredNorm();
  return log_likelihood_from_squared(s.norms.data(), m);
}

double ProximityModel::log_likelihood_at(const geometry::Pose& x) const {
  const std::size_t m = points_.size();
  Scratch& s = scratch(m);
  const geometry::Matrix3 rt = x.rotation().transpose();
  if (grid_) {
    grid_->closest_from_poses({&x, 1}, points_, nullptr, 0, s.norms.data(), m);
  } else {
    for (std::size_t i = 0; i < m; ++i) s.queries[i] = rt * (points_[i] - x.position);
    backend_->closest_batch({s.queries.data(), m}, {s.results.data(), m});
    for (std::size_t i = 0; i < m; ++i) s.norms[i] = s.results[i].squared_distance;
  }
  double ll = log_likelihood_from_squared(s.norms.data(), m);
  if (free_space_) {
    // Capped at 3σ so that the probe of a stray (outlier) point cannot dominate the weight.
    const double inv2var = 0.5 / (noise_.sigma * noise_.sigma);
    const double cap = 3.0 * noise_.sigma;
    const geometry::Vector3 camera = rt * (free_space_.viewpoint - x.position);
    for (const auto& probe : probes_) {
      const double depth = free_space_depth(free_space_, rt * (probe - x.position), camera);
      ll -= std::min(depth * depth, cap * cap) * inv2var;
    }
  }
  return ll;
}

double ProximityModel::mean_distance(const geometry::Pose& x) const {
  const std::size_t m = points_.size();
  Scratch& s = scratch(m);
  if (grid_) {
    grid_->closest_from_poses({&x, 1}, points_, nullptr, 0, s.norms.data(), m);
  } else {
    for (std::size_t i = 0; i < m; ++i) s.queries[i] = x.inverse_transform(points_[i]);
    backend_->closest_batch({s.queries.data(), m}, {s.results.data(), m});
    for (std::size_t i = 0; i < m; ++i) s.norms[i] = s.results[i].squared_distance;
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < m; ++i) sum += std::sqrt(s.norms[i]);
  return sum / static_cast<double>(m);
}

}  // namespace vtloc::mupf
