#include "engine/core/stamp.hpp"

#include <gtest/gtest.h>

using namespace adit::core;

TEST(Stamp, RosSecNsecRoundTripIsExact) {
  const Stamp s = Stamp::fromSecNsec(1700000000u, 123456789u);
  EXPECT_EQ(s.ns, 1700000000123456789LL);
  EXPECT_EQ(s.rosSec(), 1700000000u);
  EXPECT_EQ(s.rosNsec(), 123456789u);
}

TEST(Stamp, SecondsConversionRoundsToNearestNanosecond) {
  EXPECT_EQ(Stamp::fromSeconds(1.5).ns, 1500000000LL);
  EXPECT_EQ(Stamp::fromSeconds(2.0000000004).ns, 2000000000LL);
  EXPECT_EQ(Stamp::fromSeconds(-0.25).ns, -250000000LL);
  EXPECT_NEAR(Stamp{1500000000LL}.seconds(), 1.5, 1e-15);
}

TEST(Stamp, DurationArithmetic) {
  const Stamp a{1000}, b{4500};
  EXPECT_EQ((b - a).ns, 3500);
  EXPECT_EQ((a + Duration{3500}), b);
  EXPECT_LT(a, b);
}

TEST(Stamp, FormatSecondsIsExactDecimal) {
  EXPECT_EQ(formatSeconds(Stamp::fromSecNsec(1700000000u, 5u)), "1700000000.000000005");
  EXPECT_EQ(formatSeconds(Stamp{1999999999}, 6), "2.000000");
  EXPECT_EQ(formatSeconds(Stamp{-1500000000}, 3), "-1.500");
  EXPECT_EQ(formatSeconds(Stamp{42000000000}, 0), "42");
}
