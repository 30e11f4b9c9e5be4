// Systematic resampling replication bounds, N_eff and log-domain normalisation.
#include "vtloc/mupf/resampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "vtloc/mupf/unscented_particle_filter.h"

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

TEST(Resampling, TheOffsetChoosesBetweenFloorAndCeil) {
  // N = 2, w = {0.25, 0.75}: the targets are u/2 and (u + 1)/2, so particle 0 is picked exactly
  // when u/2 < 0.25.
  const std::vector<double> w = {0.25, 0.75};
  for (double u : {0.0, 0.1, 0.3, 0.499}) {
    EXPECT_EQ(systematic_resample(w, u), (std::vector<std::size_t>{0, 1})) << "u=" << u;
  }
  for (double u : {0.5, 0.6, 0.8, 0.999}) {
    EXPECT_EQ(systematic_resample(w, u), (std::vector<std::size_t>{1, 1})) << "u=" << u;
  }
}

namespace {

/// Whether the mean replication counts over `draws` resamplings equal N·wᵢ. Each count is
/// ⌊N wᵢ⌋ or ⌈N wᵢ⌉, a Bernoulli variable on top of the floor with p = frac(N wᵢ), so its mean
/// over M independent draws has standard deviation √(p(1 − p)/M); allow 5 of them (a false
/// failure has probability < 1e-5 over all components; the draws are seeded anyway).
void expect_unbiased(const std::vector<double>& w, const std::vector<double>& count_sum,
                     int draws) {
  const double n = static_cast<double>(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double nw = n * w[i];
    const double p = nw - std::floor(nw);
    const double sd = std::sqrt(p * (1.0 - p) / draws);
    EXPECT_NEAR(count_sum[i] / draws, nw, 5.0 * sd + 1e-12) << "i=" << i;
  }
}

}  // namespace

TEST(Resampling, SystematicIsUnbiasedOverUniformOffsets) {
  const std::vector<double> w = {0.02, 0.13, 0.31, 0.07, 0.22, 0.05, 0.2};
  std::mt19937_64 g(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int draws = 20000;
  std::vector<double> count_sum(w.size(), 0.0);
  for (int d = 0; d < draws; ++d)
    for (std::size_t i : systematic_resample(w, unit(g))) count_sum[i] += 1.0;
  expect_unbiased(w, count_sum, draws);
}

TEST(Resampling, TheFilterDrawsAFreshOffsetEachTime) {
  // Four particles 1 m apart with fixed unequal weights, prediction only (the weights stay) and
  // no process noise (the states stay within µm): after a step that resamples, each particle's
  // ancestor is the original particle nearest to it. Over many filter seeds the mean counts must
  // be N·wᵢ, which a fixed offset cannot give (u = 0.5 always gives {0, 1, 1, 2}).
  const std::vector<double> w = {0.05, 0.15, 0.3, 0.5};
  const int draws = 2000;
  std::vector<double> count_sum(w.size(), 0.0);
  for (int d = 0; d < draws; ++d) {
    FilterConfig cfg;
    cfg.particles = 4;
    cfg.seed = 1000 + static_cast<std::uint64_t>(d);
    cfg.process_noise.setZero();
    cfg.correction = false;
    cfg.resample_threshold = 1.0;
    cfg.compute_map = false;
    UnscentedParticleFilter filter(cfg);
    ParticleSet set(4);
    for (std::size_t i = 0; i < 4; ++i) {
      set[i].state.position = vtloc::geometry::Vector3(static_cast<double>(i), 0.0, 0.0);
      set[i].log_weight = std::log(w[i]);
    }
    filter.initialise(set);
    MotionInput u;
    u.dt = 1.0;
    ASSERT_TRUE(filter.step(nullptr, {}, u).resampled);
    for (const Particle& p : filter.particles()) {
      const double x = p.state.position.x();
      const auto ancestor = static_cast<std::size_t>(std::lround(x));
      ASSERT_NEAR(x, static_cast<double>(ancestor), 1e-3);
      count_sum[ancestor] += 1.0;
    }
  }
  expect_unbiased(w, count_sum, draws);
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
