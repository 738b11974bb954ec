#include "engine/eval/association.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "engine/core/error.hpp"

using namespace adit;
using eval::associate;
using eval::AssociationParams;

namespace {

core::Trajectory trajectoryAt(const std::vector<double>& seconds) {
  core::Trajectory t;
  for (double s : seconds) t.push_back({core::Stamp::fromSeconds(s), core::makePose3(s, 0, 0, 0, 0, 0)});
  return t;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Association, PairsJitteredStampsWithinMaxDiffAndDropsTheRest) {
  std::vector<double> r, e;
  // Jitter of 0, +4, -4, +9, -12 (too far), +20 (too far) ms, repeating.
  const double jitter[] = {0, 0.004, -0.004, 0.009, -0.012, 0.020};
  for (int i = 0; i < 60; ++i) {
    r.push_back(100 + 0.1 * i);
    e.push_back(100 + 0.1 * i + jitter[i % 6]);
  }
  const auto a = associate(trajectoryAt(r), trajectoryAt(e), AssociationParams{});
  ASSERT_EQ(a.size(), 40u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a.ref_index[k], a.est_index[k]);
    EXPECT_LT(a.ref_index[k] % 6, 4u);
    if (k) {
      EXPECT_GT(a.ref_index[k], a.ref_index[k - 1]);
    }
  }
  AssociationParams wide;
  wide.max_diff = 0.025;
  EXPECT_EQ(associate(trajectoryAt(r), trajectoryAt(e), wide).size(), 60u);
}

TEST(Association, OffsetIsAddedToTheEstimateStamps) {
  std::vector<double> r, e;
  for (int i = 0; i < 10; ++i) {
    r.push_back(10 + 0.1 * i);
    e.push_back(10 + 0.1 * i - 0.55);  // the estimate's clock runs 0.55 s behind
  }
  AssociationParams p;
  p.offset = 0.55;
  const auto a = associate(trajectoryAt(r), trajectoryAt(e), p);
  ASSERT_EQ(a.size(), 10u);
  EXPECT_EQ(a.ref_index.front(), 0u);
  EXPECT_EQ(a.est_index.front(), 0u);
}

TEST(Association, EachStampOfTheShorterTrajectoryFindsItsNearestPartner) {
  // A 20 Hz estimate against a 100 Hz reference: every estimate stamp pairs with the
  // reference stamp it hits (nearest of five candidates within 10 ms).
  std::vector<double> r, e;
  for (int i = 0; i < 100; ++i) r.push_back(0.01 * i);
  for (int i = 0; i < 20; ++i) e.push_back(0.05 * i + 0.001);
  const auto a = associate(trajectoryAt(r), trajectoryAt(e), AssociationParams{});
  ASSERT_EQ(a.size(), 20u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a.est_index[k], k);
    EXPECT_EQ(a.ref_index[k], 5 * k);
  }
}

TEST(Association, PairsAreOneToOneAndTheCloserPairStays) {
  // 0.000 and 0.006 both have 0.004 as nearest partner: the closer (0.006) stays.
  const auto shorter = trajectoryAt({0.0, 0.006, 1.0});
  const auto longer = trajectoryAt({0.004, 0.5, 0.7, 1.0});
  AssociationParams p;
  p.min_pairs = 2;
  const auto a = associate(longer, shorter, p);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a.est_index[0], 1u);
  EXPECT_EQ(a.ref_index[0], 0u);
  EXPECT_EQ(a.est_index[1], 2u);
  EXPECT_EQ(a.ref_index[1], 3u);
}

TEST(Association, TrajectoriesThatDoNotOverlapAreAnErrorGivingBothSpans) {
  const std::string msg = messageOf([] {
    associate(trajectoryAt({0, 1, 2}), trajectoryAt({50, 51, 52}), AssociationParams{}, "truth.tum", "est.tum");
  });
  EXPECT_NE(msg.find("est.tum"), std::string::npos) << msg;
  EXPECT_NE(msg.find("does not overlap in time with truth.tum"), std::string::npos) << msg;
  EXPECT_NE(msg.find("50.000 .. 52.000 s"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0.000 .. 2.000 s"), std::string::npos) << msg;
}

TEST(Association, FewerThanThreePairsIsAnError) {
  const std::string msg = messageOf([] {
    associate(trajectoryAt({0, 1, 2, 3}), trajectoryAt({0.5, 1.0, 2.0}), AssociationParams{}, "r", "e.tum");
  });
  EXPECT_NE(msg.find("e.tum"), std::string::npos) << msg;
  EXPECT_NE(msg.find("only 2 of its poses"), std::string::npos) << msg;
}

TEST(Association, EmptyTrajectoryIsAnErrorNamingIt) {
  const std::string msg = messageOf([] {
    associate(trajectoryAt({0, 1, 2}), core::Trajectory{}, AssociationParams{}, "r", "e.tum");
  });
  EXPECT_NE(msg.find("e.tum"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no poses"), std::string::npos) << msg;
}
