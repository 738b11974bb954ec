#include "engine/core/trajectory.hpp"

#include <gtest/gtest.h>

using namespace adit::core;

TEST(Trajectory, InterpolatesBetweenNeighboursAndRefusesOutsideItsSpan) {
  Trajectory t;
  t.push_back({Stamp{0}, makePose3(0, 0, 0, 0, 0, 0)});
  t.push_back({Stamp{1000}, makePose3(10, 0, 0, 0, 0, 0.5)});
  t.push_back({Stamp{3000}, makePose3(10, 20, 0, 0, 0, 0.5)});
  const auto mid = t.at(Stamp{500});
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->translation().x(), 5.0, 1e-12);
  EXPECT_NEAR(yawOf(*mid), 0.25, 1e-12);
  EXPECT_NEAR(t.at(Stamp{2000})->translation().y(), 10.0, 1e-12);
  EXPECT_FALSE(t.at(Stamp{-1}));
  EXPECT_FALSE(t.at(Stamp{3001}));
  EXPECT_NEAR(t.length(), 30.0, 1e-12);
}

TEST(Trajectory, RejectsStampsThatDoNotIncrease) {
  Trajectory t;
  t.push_back({Stamp{10}, Pose3::Identity()});
  EXPECT_THROW(t.push_back({Stamp{10}, Pose3::Identity()}), std::invalid_argument);
}
