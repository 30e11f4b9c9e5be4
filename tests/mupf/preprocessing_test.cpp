// Cloud preprocessing against hand-computed expectations and a brute-force kNN statistic.
#include "vtloc/mupf/preprocessing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace vtloc;
using mupf::Points;

TEST(Preprocessing, RemovesNonFiniteAndCrops) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Points in = {{0, 0, 0}, {nan, 0, 0}, {0, inf, 0}, {0.5, 0, 0}, {2, 0, 0}};
  const Points finite = mupf::remove_non_finite(in);
  ASSERT_EQ(finite.size(), 3u);
  const Points cropped = mupf::crop_sphere(finite, {0, 0, 0}, 1.0);
  ASSERT_EQ(cropped.size(), 2u);
  EXPECT_EQ(cropped[1], geometry::Vector3(0.5, 0, 0));
}

TEST(Preprocessing, VoxelGridKeepsOneCentroidPerVoxel) {
  const Points in = {{0.01, 0.01, 0.01}, {0.03, 0.01, 0.01}, {0.15, 0.0, 0.0}, {0.02, 0.09, 0.0}};
  const Points out = mupf::voxel_downsample(in, 0.1);
  ASSERT_EQ(out.size(), 2u);  // {first, second, fourth} share voxel (0,0,0); the third is alone
  EXPECT_LT((out[0] - geometry::Vector3(0.02, 0.11 / 3, 0.02 / 3)).norm(), 1e-12);
  EXPECT_LT((out[1] - geometry::Vector3(0.15, 0, 0)).norm(), 1e-12);
  EXPECT_EQ(mupf::voxel_downsample(in, 0.1), out);  // deterministic
  EXPECT_THROW(mupf::voxel_downsample(in, 0.0), std::invalid_argument);
}

TEST(Preprocessing, StatisticalOutlierRemovalMatchesBruteForce) {
  std::mt19937 g(2);
  std::normal_distribution<double> n(0.0, 0.01);
  Points in;
  for (int i = 0; i < 400; ++i) in.emplace_back(n(g), n(g), n(g));
  in.emplace_back(0.3, 0.3, 0.3);  // isolated
  in.emplace_back(-0.2, 0.1, 0.0);
  const int k = 8;
  const double ratio = 1.0;
  // Brute-force reference of the same rule.
  std::vector<double> md(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    std::vector<double> d;
    for (std::size_t j = 0; j < in.size(); ++j)
      if (j != i) d.push_back((in[i] - in[j]).norm());
    std::sort(d.begin(), d.end());
    double s = 0;
    for (int j = 0; j < k; ++j) s += d[j];
    md[i] = s / k;
  }
  double mu = 0, var = 0;
  for (double v : md) mu += v;
  mu /= md.size();
  for (double v : md) var += (v - mu) * (v - mu);
  const double thr = mu + ratio * std::sqrt(var / md.size());
  Points expected;
  for (std::size_t i = 0; i < in.size(); ++i)
    if (md[i] <= thr) expected.push_back(in[i]);
  const Points out = mupf::remove_statistical_outliers(in, k, ratio);
  EXPECT_EQ(out, expected);
  EXPECT_EQ(std::count(out.begin(), out.end(), geometry::Vector3(0.3, 0.3, 0.3)), 0);
}
