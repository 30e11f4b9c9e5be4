// The summary statistics every tool and benchmark reports, against values worked by hand.
#include "vtloc/geometry/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace vtloc::geometry;

TEST(Statistics, MedianOfOddAndEvenCounts) {
  EXPECT_EQ(median({}), 0.0);
  EXPECT_EQ(median({4.0}), 4.0);
  EXPECT_EQ(median({9.0, 1.0, 5.0}), 5.0);
  EXPECT_EQ(median({9.0, 1.0, 5.0, 3.0}), 4.0);  // (3 + 5) / 2
  EXPECT_EQ(median({2.0, 2.0, 2.0, 7.0}), 2.0);
}

TEST(Statistics, QuantileIsTheNearestRank) {
  const std::vector<double> ten = {10, 1, 9, 2, 8, 3, 7, 4, 6, 5};
  EXPECT_EQ(quantile(ten, 0.9), 9.0);    // ceil(9) = 9th smallest
  EXPECT_EQ(quantile(ten, 0.91), 10.0);  // ceil(9.1) = 10th
  EXPECT_EQ(quantile(ten, 0.5), 5.0);
  EXPECT_EQ(quantile(ten, 1.0), 10.0);
  EXPECT_EQ(quantile(ten, 0.0), 1.0);
  EXPECT_EQ(quantile({}, 0.5), 0.0);
}

TEST(Statistics, Rmse) {
  EXPECT_EQ(rmse({}), 0.0);
  EXPECT_DOUBLE_EQ(rmse({3.0, -4.0}), std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(rmse({2.0, 2.0, 2.0}), 2.0);
}
