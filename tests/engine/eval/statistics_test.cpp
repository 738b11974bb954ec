#include "engine/eval/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using adit::eval::computeStatistics;

TEST(Statistics, MatchHandComputedValuesForAnOddCount) {
  // errors 1 2 3 4 10: mean 4, median 3, squares 1+4+9+16+100 = 130, deviations from the
  // mean -3 -2 -1 0 6 -> 9+4+1+0+36 = 50, population variance 10.
  const auto s = computeStatistics({3, 1, 10, 4, 2});
  EXPECT_EQ(s.count, 5u);
  EXPECT_NEAR(s.mean, 4.0, 1e-12);
  EXPECT_NEAR(s.median, 3.0, 1e-12);
  EXPECT_NEAR(s.sse, 130.0, 1e-12);
  EXPECT_NEAR(s.rmse, std::sqrt(26.0), 1e-12);
  EXPECT_NEAR(s.std, std::sqrt(10.0), 1e-12);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 10.0);
}

TEST(Statistics, MedianOfAnEvenCountIsTheMeanOfTheMiddleTwo) {
  EXPECT_NEAR(computeStatistics({4, 1, 3, 2}).median, 2.5, 1e-12);
  EXPECT_NEAR(computeStatistics({7, 7}).median, 7.0, 1e-12);
}

TEST(Statistics, StdIsThePopulationStdAndStableForALargeMean) {
  // numpy.std([1e9 + 1, 1e9 + 3]) = 1
  EXPECT_NEAR(computeStatistics({1e9 + 1, 1e9 + 3}).std, 1.0, 1e-6);
  EXPECT_EQ(computeStatistics({5}).std, 0.0);
}

TEST(Statistics, EmptyListIsRejected) { EXPECT_THROW(computeStatistics({}), std::invalid_argument); }
