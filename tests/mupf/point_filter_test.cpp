// Proximity likelihood against brute-force distances; prediction-only propagation statistics;
// a small static localisation converges from a nearby prior.
#include "vtloc/mupf/point_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "brute_force_backend.h"
#include "vtloc/geometry/primitives.h"
#include "vtloc/mupf/free_space.h"

using namespace vtloc;

TEST(ProximityModel, LikelihoodIsTheGaussianUniformMixtureOfDistances) {
  const auto mesh = geometry::make_box(0.2, 0.1, 0.05);
  auto backend = std::make_shared<test::BruteForceBackend>(mesh);
  const geometry::Pose x = geometry::Pose::from_euler_zyx({0.1, 0.2, 0.0}, 0.5, 0.2, -0.3);
  const std::vector<geometry::Vector3> pts = {
      x.transform({0.1, 0.0, 0.0}) + geometry::Vector3(0.004, 0, 0),
      x.transform({0.0, 0.05, 0.0}) + geometry::Vector3(0.0, 0.0, 0.03),
      {1.0, 1.0, 1.0}};
  mupf::ProximityNoise noise;
  noise.sigma = 0.005;
  noise.outlier_probability = 0.1;
  noise.outlier_density = 2.0;
  const mupf::ProximityModel model(backend, pts, noise);
  double expected = 0;
  for (const auto& p : pts) {
    const double d2 = backend->closest(x.inverse_transform(p)).squared_distance;
    const double g =
        0.9 * std::exp(-0.5 * d2 / 25e-6) / std::pow(2 * std::numbers::pi * 25e-6, 1.5);
    expected += std::log(g + 0.1 * 2.0);
  }
  EXPECT_NEAR(model.log_likelihood_at(x), expected, 1e-9);
  Eigen::VectorXd h(model.size());
  model.predict(x, h);
  EXPECT_NEAR(model.log_likelihood(model.measurement() - h), expected, 1e-9);
}

TEST(PointFilter, PredictionOnlyKeepsWeightsAndSpreadsByQ) {
  auto backend = std::make_shared<test::BruteForceBackend>(geometry::make_box(0.2, 0.1, 0.05));
  mupf::FilterConfig cfg;
  cfg.particles = 4000;
  cfg.compute_map = false;
  cfg.process_noise << 1e-4, 4e-4, 1e-8, 1e-3, 1e-6, 1e-6;  // tiny z: near-singular Q
  mupf::PointFilter filter(cfg, backend);
  mupf::ParticleSet set(4000);
  for (auto& p : set) p.covariance = geometry::Matrix6::Identity() * 1e-6;
  filter.initialise(set);  // all at the identity
  mupf::InputAccumulator acc;
  acc.set_velocity({0.1, 0.0, 0.0});
  for (int k = 0; k < 10; ++k) {
    acc.advance(0.1);
    mupf::PointStep s;  // no points: prediction only
    s.input = acc.take();
    const auto r = filter.step(s);
    EXPECT_NEAR(r.effective_sample_size, 4000.0, 1e-6);
  }
  // After 1 s: mean x = 0.1 m, variances = Q · 1 s.
  geometry::Vector3 mean = geometry::Vector3::Zero();
  for (const auto& p : filter.core().particles()) mean += p.state.position;
  mean /= 4000.0;
  geometry::Vector3 var = geometry::Vector3::Zero();
  for (const auto& p : filter.core().particles()) var += (p.state.position - mean).cwiseAbs2();
  var /= 4000.0;
  EXPECT_NEAR(mean.x(), 0.1, 4 * std::sqrt(1e-4 / 4000));
  EXPECT_NEAR(var.x() / 1e-4, 1.0, 0.1);
  EXPECT_NEAR(var.y() / 4e-4, 1.0, 0.1);
  EXPECT_NEAR(var.z() / 1e-8, 1.0, 0.1);
  EXPECT_TRUE(filter.core().particles()[0].covariance.allFinite());
}

TEST(PointFilter, LocalisesTheBoxFromANearbyPrior) {
  const auto mesh = geometry::make_box(0.24, 0.17, 0.055);
  auto backend = std::make_shared<test::BruteForceBackend>(mesh);
  const geometry::Pose truth = geometry::Pose::from_euler_zyx({0.4, 0.0, 0.1}, 0.2, -0.1, 0.15);
  std::mt19937 g(1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> n(0, 0.002);
  std::vector<geometry::Vector3> cloud;  // three faces: +x, +y, +z
  for (int i = 0; i < 60; ++i) {
    cloud.push_back(truth.transform({0.12, 0.085 * u(g), 0.0275 * u(g)}) +
                    geometry::Vector3(n(g), n(g), n(g)));
    cloud.push_back(truth.transform({0.12 * u(g), 0.085, 0.0275 * u(g)}) +
                    geometry::Vector3(n(g), n(g), n(g)));
    cloud.push_back(truth.transform({0.12 * u(g), 0.085 * u(g), 0.0275}) +
                    geometry::Vector3(n(g), n(g), n(g)));
  }
  mupf::FilterConfig cfg;
  cfg.particles = 30;
  cfg.visual.sigma = 0.002;
  cfg.prior.center = truth.position + geometry::Vector3(0.02, -0.02, 0.01);
  cfg.prior.radius = 0.03;
  cfg.prior.kernel_scale = 0.1;
  mupf::PointFilter filter(cfg, backend);
  filter.initialise();
  // Start from small angles about the truth: replace the prior rotations.
  auto set = filter.core().particles();
  for (std::size_t i = 0; i < set.size(); ++i)
    set[i].state.orientation =
        geometry::exp_so3(geometry::Vector3(0.1 * u(g), 0.1 * u(g), 0.1 * u(g))) *
        truth.orientation;
  filter.initialise(set);
  for (int k = 0; k < 8; ++k) {
    mupf::PointStep s;
    for (int i = 0; i < 30; ++i) s.points.push_back(cloud[(k * 30 + i) % cloud.size()]);
    s.input.dt = 1.0;
    filter.step(s);
  }
  EXPECT_LT((filter.map_estimate().position - truth.position).norm(), 0.005);
  EXPECT_LT(geometry::rotation_angle_between(filter.map_estimate().orientation, truth.orientation),
            0.05);
}

// A past visual set is weighed with the free-space term of the camera that took it, whatever the
// current step carries (a tactile step carries none; a later cloud may come from another camera).
TEST(PointFilter, PastVisualSetKeepsItsOwnFreeSpace) {
  const auto mesh = geometry::make_box(0.2, 0.2, 0.2);
  const auto exact = std::make_shared<const geometry::ExactBackend>(mesh);
  const geometry::Vector3 camera_a(1, 0, 0), camera_b(0, -1, 0.5);
  std::vector<geometry::Vector3> cloud;  // the +x face, seen from camera_a
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) cloud.emplace_back(0.1, -0.08 + 0.04 * i, -0.08 + 0.04 * j);
  const std::vector<geometry::Vector3> contacts = {{0.0, 0.1, 0.0}, {0.0, 0.0, 0.1}};
  // Particles and weights after the second (tactile) step.
  auto run = [&](const mupf::FreeSpace& second_free_space) {
    mupf::FilterConfig cfg;
    cfg.particles = 21;
    cfg.seed = 7;
    cfg.memory = mupf::MemoryMode::static_object;
    cfg.memory_window = 2;
    cfg.resample_threshold = 0.0;  // keep the weights to compare
    cfg.visual.sigma = 0.01;
    mupf::PointFilter filter(cfg, exact);
    // Near the truth (the identity), shifted along x by up to ±1 cm: the probes of camera_b
    // (offset mostly along −y) fall inside the box by amounts that depend on the shift.
    mupf::ParticleSet set(21);
    for (std::size_t i = 0; i < set.size(); ++i) {
      set[i].state.position.x() = 0.001 * (static_cast<double>(i) - 10.0);
      set[i].covariance = geometry::Matrix6::Identity() * 1e-8;
    }
    filter.initialise(set);
    mupf::PointStep first;
    first.points = cloud;
    first.input.dt = 0.1;
    first.free_space = mupf::make_free_space(exact, nullptr, camera_a);
    filter.step(first);
    mupf::PointStep second;
    second.points = contacts;
    second.modality = mupf::Modality::tactile;
    second.input.dt = 0.1;
    second.free_space = second_free_space;
    filter.step(second);
    std::vector<double> out;
    for (const auto& p : filter.core().particles()) {
      for (int k = 0; k < 3; ++k) out.push_back(p.state.position[k]);
      out.push_back(p.log_weight);
    }
    return out;
  };
  const auto reference = run({});
  EXPECT_EQ(run(mupf::make_free_space(exact, nullptr, camera_b)), reference);
  EXPECT_EQ(run(mupf::make_free_space(exact, nullptr, camera_a)), reference);
}
