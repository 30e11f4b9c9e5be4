// Systematic resampling replication bounds, N_eff and log-domain normalisation.
#include "vtloc/mupf/resampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace vtloc::mupf;

TEST(Resampling, SystematicCountsAreFloorOrCeilOfNw) {
  std::mt19937 g(1);
  std::exponential_distribution<double> e(1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const std::size_t n = 5 + trial * 7;
    std::vector<double> w(n);
    double s = 0;
    for (auto& v : w) s += (v = trial % 5 == 0 ? std::pow(e(g), 6.0) : e(g));
    for (auto& v : w) v /= s;
    for (double u : {0.0, 0.25, 0.5, 0.999999}) {
      const auto idx = systematic_resample(w, u);
      ASSERT_EQ(idx.size(), n);
      std::vector<int> count(n, 0);
      for (std::size_t j = 0; j < n; ++j) {
        ASSERT_LT(idx[j], n);
        if (j > 0) {
          EXPECT_GE(idx[j], idx[j - 1]);
        }
        ++count[idx[j]];
      }
      for (std::size_t i = 0; i < n; ++i) {
        const double nw = static_cast<double>(n) * w[i];
        EXPECT_GE(count[i], std::floor(nw - 1e-9)) << "i=" << i << " Nw=" << nw;
        EXPECT_LE(count[i], std::ceil(nw + 1e-9)) << "i=" << i << " Nw=" << nw;
      }
    }
  }
}

TEST(Resampling, NeverOverrunsWhenTheWeightsSumBelowOne) {
  std::vector<double> w = {0.3, 0.3, 0.3999999, 0.0};  // sum < 1, last weight zero
  const auto idx = systematic_resample(w, 0.999999);
  for (auto i : idx) EXPECT_LT(i, 3u);
}

TEST(Resampling, RejectsInvalidWeights) {
  EXPECT_THROW(systematic_resample(std::vector<double>{0.5, std::nan("")}, 0.1),
               std::invalid_argument);
  EXPECT_THROW(systematic_resample(std::vector<double>{0.0, 0.0}, 0.1), std::invalid_argument);
  EXPECT_THROW(systematic_resample(std::vector<double>{1.0}, 1.0), std::invalid_argument);
}

TEST(Resampling, EffectiveSampleSize) {
  EXPECT_NEAR(effective_sample_size(std::vector<double>(10, 0.1)), 10.0, 1e-12);
  EXPECT_NEAR(effective_sample_size(std::vector<double>{1.0, 0.0, 0.0}), 1.0, 1e-12);
  // 1 / (0.5² + 0.25² + 0.25²) = 1 / 0.375
  EXPECT_NEAR(effective_sample_size(std::vector<double>{0.5, 0.25, 0.25}), 1.0 / 0.375, 1e-12);
}

TEST(Resampling, LogDomainNormalisationSurvivesUnderflowAndNaN) {
  std::vector<double> w;
  // exp(−2000) underflows in linear arithmetic; the ratio e^1 must survive.
  EXPECT_TRUE(normalise_log_weights(std::vector<double>{-2000.0, -2001.0}, w));
  EXPECT_NEAR(w[0] / w[1], std::exp(1.0), 1e-9);
  EXPECT_NEAR(w[0] + w[1], 1.0, 1e-12);
  EXPECT_TRUE(normalise_log_weights(std::vector<double>{std::nan(""), 0.0}, w));
  EXPECT_EQ(w[0], 0.0);
  EXPECT_EQ(w[1], 1.0);
  const double ninf = -std::numeric_limits<double>::infinity();
  EXPECT_FALSE(normalise_log_weights(std::vector<double>{ninf, ninf}, w));
  EXPECT_EQ(w[0], 0.5);
  EXPECT_NEAR(log_sum_exp(std::vector<double>{std::log(2.0), std::log(3.0)}), std::log(5.0), 1e-12);
}
