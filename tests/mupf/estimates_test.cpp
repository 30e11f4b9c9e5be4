// The Saha MAP against a brute-force evaluation with explicit inverses and determinants.
#include "vtloc/mupf/estimates.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>

using namespace vtloc;

TEST(SahaMap, EqualsBruteForce) {
  std::mt19937 g(4);
  std::normal_distribution<double> d;
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 3 + trial % 6;
    geometry::Vector6 qd;
    qd << 1e-3, 2e-3, 5e-4, 1e-2, 2e-2, 5e-3;
    const geometry::Matrix6 q = qd.asDiagonal();
    std::vector<geometry::Pose> x(n), prev(n);
    std::vector<double> ll(n), w(n);
    double ws = 0;
    for (std::size_t i = 0; i < n; ++i) {
      geometry::Vector6 a, b;
      for (int k = 0; k < 6; ++k) {
        a[k] = 0.05 * d(g);
        b[k] = 0.05 * d(g);
      }
      x[i] = geometry::Pose().oplus(a);
      prev[i] = geometry::Pose().oplus(b);
      ll[i] = 3.0 * d(g);
      ws += (w[i] = std::abs(d(g)) + 0.01);
    }
    for (auto& v : w) v /= ws;
    w[n - 1] = 0.0;  // zero weights must simply drop out
    std::vector<double> scores;
    const std::size_t best = mupf::saha_map_index(x, ll, prev, w, mupf::Gaussian6(q), &scores);
    // Brute force in the linear domain with the textbook density.
    const geometry::Matrix6 qi = q.inverse();
    const double norm = 1.0 / std::sqrt(std::pow(2 * std::numbers::pi, 6) * q.determinant());
    std::size_t bf_best = 0;
    double bf_max = -1;
    for (std::size_t i = 0; i < n; ++i) {
      double sum = 0;
      for (std::size_t j = 0; j < n; ++j) {
        const geometry::Vector6 e = x[i].ominus(prev[j]);
        sum += w[j] * norm * std::exp(-0.5 * e.dot(qi * e));
      }
      const double v = std::exp(ll[i]) * sum;
      EXPECT_NEAR(scores[i], std::log(v), 1e-9 * std::max(1.0, std::abs(std::log(v))));
      if (v > bf_max) {
        bf_max = v;
        bf_best = i;
      }
    }
    EXPECT_EQ(best, bf_best);
  }
}

TEST(WeightedMean, PositionAndRotation) {
  std::vector<geometry::Pose> x(3);
  x[0].position = {1, 0, 0};
  x[1].position = {0, 1, 0};
  x[2].position = {0, 0, 1};
  x[0].orientation = geometry::exp_so3({0.1, 0, 0});
  x[1].orientation = geometry::exp_so3({0.1, 0, 0});
  x[2].orientation = geometry::exp_so3({0.1, 0, 0});
  const std::vector<double> w = {0.5, 0.25, 0.25};
  const geometry::Pose m = mupf::weighted_mean(x, w);
  EXPECT_LT((m.position - geometry::Vector3(0.5, 0.25, 0.25)).norm(), 1e-12);
  EXPECT_NEAR(geometry::rotation_angle_between(m.orientation, x[0].orientation), 0.0, 1e-9);
}
