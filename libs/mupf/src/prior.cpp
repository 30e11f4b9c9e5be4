#include "vtloc/mupf/prior.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vtloc::mupf {

double musso_bandwidth(int n, int particles) {
  if (n < 1 || particles < 1) throw std::invalid_argument("musso_bandwidth: n and N must be >= 1");
  const double e = 1.0 / (n + 4.0);
  return std::pow(4.0 / (n + 2.0), e) * std::pow(static_cast<double>(particles), -e);
}

geometry::Matrix6 prior_covariance(const PriorConfig& prior) {
  const double pi2 = std::numbers::pi * std::numbers::pi;
  const double rot = prior.rotation == PriorRotation::thesis ? pi2 / 12.0 : (pi2 / 3.0 + 2.0) / 3.0;
  geometry::Vector6 d;
  const double pos = std::max(prior.radius * prior.radius / 3.0, 1e-10);
  d << pos, pos, pos, rot, rot, rot;
  return d.asDiagonal();
}

Eigen::Quaterniond uniform_rotation(Rng& rng) {
  Eigen::Vector4d v;
  do {
    for (int i = 0; i < 4; ++i) v[i] = rng.normal();
  } while (v.norm() < 1e-12);
  v.normalize();
  return Eigen::Quaterniond(v[0], v[1], v[2], v[3]);
}

ParticleSet sample_prior(const PriorConfig& prior, int particles, std::uint64_t seed) {
  if (particles < 1) throw std::invalid_argument("sample_prior: particles must be >= 1");
  const double h = prior.kernel_scale > 0.0 ? prior.kernel_scale : musso_bandwidth(6, particles);
  const geometry::Matrix6 cov = h * h * prior_covariance(prior);
  ParticleSet set(static_cast<std::size_t>(particles));
  const double log_w = -std::log(static_cast<double>(particles));
  const double half_pi = 0.5 * std::numbers::pi;
  for (int i = 0; i < particles; ++i) {
    Rng rng(stream_seed(seed, 0, static_cast<std::uint64_t>(i)));
    Particle& p = set[static_cast<std::size_t>(i)];
    geometry::Vector3 t;
    for (int k = 0; k < 3; ++k) t[k] = prior.center[k] + rng.uniform(-prior.radius, prior.radius);
    if (prior.rotation == PriorRotation::thesis) {
      const double phi = rng.uniform(-half_pi, half_pi);
      const double theta = rng.uniform(-half_pi, half_pi);
      const double psi = rng.uniform(-half_pi, half_pi);
      p.state = geometry::Pose::from_euler_zyx(t, phi, theta, psi);
    } else {
      p.state.position = t;
      p.state.orientation = uniform_rotation(rng);
    }
    p.covariance = cov;
    p.log_weight = log_w;
  }
  return set;
}

ParticleSet particles_around(const geometry::Pose& center, int count, double sigma_position,
                             double sigma_rotation, std::uint64_t seed) {
  if (count < 1) throw std::invalid_argument("particles_around: count must be >= 1");
  if (!(sigma_position >= 0.0) || !(sigma_rotation >= 0.0) || !std::isfinite(sigma_position) ||
      !std::isfinite(sigma_rotation))
    throw std::invalid_argument("particles_around: sigmas must be finite and >= 0");
  geometry::Matrix6 cov = geometry::Matrix6::Zero();
  cov.diagonal() << sigma_position * sigma_position, sigma_position * sigma_position,
      sigma_position * sigma_position, sigma_rotation * sigma_rotation,
      sigma_rotation * sigma_rotation, sigma_rotation * sigma_rotation;
  ParticleSet set(static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < set.size(); ++i) {
    Rng rng(stream_seed(seed, 0, i));
    geometry::Vector6 d = rng.normal6();
    d.head<3>() *= sigma_position;
    d.tail<3>() *= sigma_rotation;
    set[i].state = center.oplus(d);
    set[i].covariance = cov;
    set[i].log_weight = 0.0;
  }
  return set;
}

}  // namespace vtloc::mupf
