// Particles around a pose (the start of tactile tracking): the tangent offsets from the centre
// have the requested covariance, each particle carries it, and bad arguments are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "vtloc/mupf/prior.h"

using namespace vtloc;

TEST(ParticlesAround, OffsetsHaveTheRequestedCovariance) {
  const geometry::Pose center = geometry::Pose::from_euler_zyx({0.4, -0.1, 0.1}, 2.17, 0.3, -0.2);
  const int n = 20000;
  const double sp = 0.004, sr = 0.035;
  const mupf::ParticleSet set = mupf::particles_around(center, n, sp, sr, 11);
  ASSERT_EQ(set.size(), static_cast<std::size_t>(n));
  geometry::Vector6 mean = geometry::Vector6::Zero();
  geometry::Matrix6 cov = geometry::Matrix6::Zero();
  for (const auto& p : set) {
    const geometry::Vector6 d = p.state.ominus(center);
    mean += d / n;
    cov += d * d.transpose() / n;
    EXPECT_EQ(p.log_weight, 0.0);
    EXPECT_EQ(p.covariance(0, 0), sp * sp);
    EXPECT_EQ(p.covariance(5, 5), sr * sr);
  }
  for (int i = 0; i < 6; ++i) {
    const double s = i < 3 ? sp : sr;
    // Mean: standard error s/√N; variance: relative standard error √(2/N) = 1 %; 5 of each.
    EXPECT_NEAR(mean[i], 0.0, 5.0 * s / std::sqrt(n)) << i;
    EXPECT_NEAR(cov(i, i), s * s, 0.05 * s * s) << i;
    for (int j = 0; j < i; ++j)
      EXPECT_NEAR(cov(i, j), 0.0, 5.0 * s * (j < 3 ? sp : sr) / std::sqrt(n));
  }
  // Reproducible: the same seed gives the same set, another seed another one.
  EXPECT_EQ(mupf::particles_around(center, 3, sp, sr, 11)[2].state.position, set[2].state.position);
  EXPECT_NE(mupf::particles_around(center, 3, sp, sr, 12)[2].state.position, set[2].state.position);
}

TEST(ParticlesAround, RefusesBadArguments) {
  const geometry::Pose c;
  EXPECT_THROW(mupf::particles_around(c, 0, 0.01, 0.01, 1), std::invalid_argument);
  EXPECT_THROW(mupf::particles_around(c, 10, -0.01, 0.01, 1), std::invalid_argument);
  EXPECT_THROW(mupf::particles_around(c, 10, 0.01, std::nan(""), 1), std::invalid_argument);
}
