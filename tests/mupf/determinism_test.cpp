// Same seed, 1 thread vs 2 threads: bit-identical particles and estimates.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <memory>
#include <random>

#include "brute_force_backend.h"
#include "vtloc/geometry/primitives.h"
#include "vtloc/mupf/point_filter.h"

using namespace vtloc;

namespace {

mupf::ParticleSet run(int threads, std::uint64_t seed, geometry::Pose* map) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  auto backend = std::make_shared<test::BruteForceBackend>(geometry::make_box(0.24, 0.17, 0.055));
  mupf::FilterConfig cfg;
  cfg.particles = 64;
  cfg.seed = seed;
  cfg.prior.radius = 0.1;
  cfg.memory = mupf::MemoryMode::static_object;
  cfg.memory_window = 3;
  cfg.regularise = true;
  cfg.resample_threshold = 0.9;  // resample (and regularise) often
  mupf::PointFilter filter(cfg, backend);
  filter.initialise();
  std::mt19937 g(5);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (int k = 0; k < 5; ++k) {
    mupf::PointStep step;
    for (int i = 0; i < 12; ++i) step.points.emplace_back(u(g), u(g), 0.0275);
    step.input.dt = 1.0;
    filter.step(step);
  }
  *map = filter.map_estimate();
  return filter.core().particles();
}

}  // namespace

TEST(Determinism, OneAndTwoThreadsGiveIdenticalResults) {
  geometry::Pose m1, m2, m3;
  const auto a = run(1, 42, &m1);
  const auto b = run(2, 42, &m2);
  const auto c = run(2, 43, &m3);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].state.position, b[i].state.position);
    EXPECT_EQ(a[i].state.orientation.coeffs(), b[i].state.orientation.coeffs());
    EXPECT_EQ(a[i].covariance, b[i].covariance);
    EXPECT_EQ(a[i].log_weight, b[i].log_weight);
  }
  EXPECT_EQ(m1.position, m2.position);
  EXPECT_NE(a[0].state.position, c[0].state.position);  // the seed matters
}
