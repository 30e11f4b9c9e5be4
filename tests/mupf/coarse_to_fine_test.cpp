// The localisation's coarse-to-fine pieces: UnscentedParticleFilter::retain (the kept particles,
// their weights renormalised, bad index lists refused) and LocalizerOptions::keep_particles (the
// best particles are the ones kept: a schedule that keeps a handful of 150 still localises a box
// seen from one side, which keeping arbitrary ones would not).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vtloc/geometry/exact_backend.h"
#include "vtloc/geometry/metrics.h"
#include "vtloc/geometry/object_library.h"
#include "vtloc/mupf/localizer.h"
#include "vtloc/mupf/unscented_particle_filter.h"

using namespace vtloc;

TEST(Retain, KeepsTheChosenParticlesWithRenormalisedWeights) {
  mupf::FilterConfig cfg;
  mupf::UnscentedParticleFilter f(cfg);
  mupf::ParticleSet set(5);
  const double w[5] = {0.1, 0.2, 0.3, 0.25, 0.15};
  for (int i = 0; i < 5; ++i) {
    set[i].state.position = geometry::Vector3(i, 0, 0);
    set[i].log_weight = std::log(w[i]);
  }
  f.initialise(set);
  f.retain({1, 3});
  ASSERT_EQ(f.particles().size(), 2u);
  EXPECT_EQ(f.particles()[0].state.position.x(), 1.0);
  EXPECT_EQ(f.particles()[1].state.position.x(), 3.0);
  const auto kept = f.weights();
  EXPECT_NEAR(kept[0], 0.2 / 0.45, 1e-12);
  EXPECT_NEAR(kept[1], 0.25 / 0.45, 1e-12);
  EXPECT_THROW(f.retain({}), std::invalid_argument);
  EXPECT_THROW(f.retain({0, 0}), std::invalid_argument);
  EXPECT_THROW(f.retain({2}), std::invalid_argument);  // only two are left
}

TEST(KeepParticles, TheBestParticlesGoOn) {
  const auto mesh = geometry::make_preset("thesis_box");
  auto exact = std::make_shared<const geometry::ExactBackend>(mesh);
  // Three faces of the box seen from one corner, 1 mm noise.
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 0.001);
  const geometry::Pose truth =
      geometry::Pose::from_euler_zyx(geometry::Vector3(0.4, 0.02, 0.1), 0.7, -0.4, 0.3);
  const geometry::Vector3 half(0.12, 0.085, 0.0275);
  std::vector<geometry::Vector3> cloud;
  for (int i = 0; i < 300; ++i) {
    const int axis = i % 3;
    geometry::Vector3 p(half.x() * u(g), half.y() * u(g), half.z() * u(g));
    p[axis] = half[axis];
    cloud.push_back(truth.transform(p) + geometry::Vector3(n(g), n(g), n(g)));
  }
  mupf::FilterConfig cfg;
  cfg.particles = 150;
  cfg.seed = 3;
  geometry::Vector3 c = geometry::Vector3::Zero();
  for (const auto& p : cloud) c += p;
  cfg.prior.center = c / static_cast<double>(cloud.size());
  mupf::LocalizerOptions o;
  o.steps = 16;
  o.rotation_hypotheses = 0;
  o.keep_particles = 5;
  o.keep_after_fraction = 0.25;
  const auto r = mupf::localize(cfg, exact, cloud, {}, o);
  EXPECT_LT(geometry::translation_error(r.map, truth), 0.005);
  EXPECT_LT(
      geometry::symmetric_rotation_error(r.map, truth, geometry::box_symmetries()) * 180 / M_PI,
      2.0);
}
