#include "engine/core/percentile.hpp"

#include <gtest/gtest.h>

using adit::core::percentile;

TEST(Percentile, InterpolatesLinearlyBetweenTheClosestRanksAsNumpy) {
  // numpy.percentile([1, 2, 3, 4], [50, 95]) = [2.5, 3.85]: h = q (n - 1), between v[floor h] and the next.
  EXPECT_NEAR(percentile({1, 2, 3, 4}, 0.5), 2.5, 1e-12);
  EXPECT_NEAR(percentile({1, 2, 3, 4}, 0.95), 3.85, 1e-12);
  EXPECT_NEAR(percentile({1, 2, 3, 4}, 0.25), 1.75, 1e-12);
}

TEST(Percentile, ZeroIsTheMinimumAndOneTheMaximum) {
  EXPECT_EQ(percentile({1, 2, 3, 4}, 0.0), 1.0);
  EXPECT_EQ(percentile({1, 2, 3, 4}, 1.0), 4.0);
}

TEST(Percentile, SortsTheValuesItIsGiven) { EXPECT_NEAR(percentile({4, 1, 3, 2}, 0.95), 3.85, 1e-12); }

TEST(Percentile, MedianOfAnOddCountIsTheMiddleValue) { EXPECT_EQ(percentile({10, 1, 7}, 0.5), 7.0); }

TEST(Percentile, ASingleValueIsEveryPercentile) {
  for (double q : {0.0, 0.5, 0.95, 1.0}) EXPECT_EQ(percentile({3.5}, q), 3.5);
}

TEST(Percentile, AnEmptyListGivesZero) {
  EXPECT_EQ(percentile({}, 0.5), 0.0);
  EXPECT_EQ(percentile({}, 0.95), 0.0);
}

TEST(Percentile, ClampsQIntoZeroOne) {
  EXPECT_EQ(percentile({1, 2, 3, 4}, -0.5), 1.0);
  EXPECT_EQ(percentile({1, 2, 3, 4}, 1.5), 4.0);
}
