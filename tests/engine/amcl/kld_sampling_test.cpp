#include "engine/amcl/kld_sampling.hpp"

#include <gtest/gtest.h>

namespace adit::amcl {

TEST(NormalQuantile, MatchesTableValues) {
  EXPECT_NEAR(normalQuantile(0.5), 0.0, 1e-9);
  EXPECT_NEAR(normalQuantile(0.975), 1.959964, 1e-6);
  EXPECT_NEAR(normalQuantile(0.99), 2.326348, 1e-6);
  EXPECT_NEAR(normalQuantile(0.01), -2.326348, 1e-6);
  EXPECT_NEAR(normalQuantile(0.999), 3.090232, 1e-6);
}

TEST(KldSampleCount, IsTheChiSquareQuantileOverTwiceTheError) {
  // Fox's bound is the Wilson-Hilferty form of chi^2_{k-1, 1-delta} / (2 err); the table
  // value of chi^2 with 99 degrees of freedom at 0.99 is 134.642.
  EXPECT_NEAR(kldSampleCount(100, 0.05, normalQuantile(0.99)), 134.642 / 0.1, 0.005 * 1346.42);
  // ... and with 9 degrees of freedom at 0.95 it is 16.919.
  EXPECT_NEAR(kldSampleCount(10, 0.01, normalQuantile(0.95)), 16.919 / 0.02, 0.01 * 845.95);
  EXPECT_EQ(kldSampleCount(1, 0.05, 2.3), 0.0);
}

TEST(KldSampleCount, RosModeUsesTheProbabilityAsQuantileAndNeedsFewerParticles) {
  EXPECT_DOUBLE_EQ(kldZ(0.99, "ros"), 0.99);
  EXPECT_NEAR(kldZ(0.99, "quantile"), 2.326348, 1e-6);
  EXPECT_LT(kldSampleCount(200, 0.05, kldZ(0.99, "ros")), 0.9 * kldSampleCount(200, 0.05, kldZ(0.99, "quantile")));
}

}  // namespace adit::amcl
