// Same seed, 1 thread vs 2 threads: bit-identical particles and estimates, on a brute-force
// backend and on the grid backend (the fused pose kernel of GridBackend::closest_from_poses and
// the point-major predict_batch, with a narrow margin so that some queries leave the grid and
// take the exact fallback).
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <memory>
#include <random>

#include "brute_force_backend.h"
#include "vtloc/geometry/grid_backend.h"
#include "vtloc/geometry/primitives.h"
#include "vtloc/mupf/point_filter.h"

using namespace vtloc;

namespace {

const geometry::TriangleMesh& box() {
  static const auto mesh = geometry::make_box(0.24, 0.17, 0.055);
  return mesh;
}

std::shared_ptr<const geometry::NearestPointBackend> make_backend(const std::string& kind) {
  if (kind == "grid") {
    geometry::GridOptions o;
    o.cell_size = 0.004;
    o.margin = 0.02;  // narrow: far particles fall back to the exact backend
    return std::make_shared<const geometry::GridBackend>(box(), o);
  }
  return std::make_shared<test::BruteForceBackend>(box());
}

mupf::ParticleSet run(const std::shared_ptr<const geometry::NearestPointBackend>& backend,
                      int points, int threads, std::uint64_t seed, geometry::Pose* map) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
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
    for (int i = 0; i < points; ++i) step.points.emplace_back(u(g), u(g), 0.0275);
    step.input.dt = 1.0;
    filter.step(step);
  }
  *map = filter.map_estimate();
  return filter.core().particles();
}

class Determinism : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(Determinism, OneAndTwoThreadsGiveIdenticalResults) {
  const auto backend = make_backend(GetParam());
  const int points = GetParam() == "grid" ? 37 : 12;  // 37: not a multiple of the kernel's 4
  geometry::Pose m1, m2, m3;
  const auto a = run(backend, points, 1, 42, &m1);
  const auto b = run(backend, points, 2, 42, &m2);
  const auto c = run(backend, points, 2, 43, &m3);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].state.position, b[i].state.position);
    EXPECT_EQ(a[i].state.orientation.coeffs(), b[i].state.orientation.coeffs());
    EXPECT_EQ(a[i].covariance, b[i].covariance);
    EXPECT_EQ(a[i].log_weight, b[i].log_weight);
  }
  EXPECT_EQ(m1.position, m2.position);
  EXPECT_EQ(m1.orientation.coeffs(), m2.orientation.coeffs());
  EXPECT_NE(a[0].state.position, c[0].state.position);  // the seed matters
}

INSTANTIATE_TEST_SUITE_P(Backends, Determinism, ::testing::Values("brute_force", "grid"));
