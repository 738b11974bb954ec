#include "engine/grid/map_metrics.hpp"

#include <gtest/gtest.h>

#include "engine/core/error.hpp"

using namespace adit;

namespace {

// A 10 m x 6 m room at 0.05 m, shifted east by `shift` cells inside a 210-cell-wide map:
// walls on its border rows / columns, free inside, unknown outside.
core::GridMap room(int shift = 0) {
  core::GridMap m(210, 120, 0.05, core::Pose2(-2.0, -1.0, 0.0), -1);
  for (int y = 0; y < m.height; ++y)
    for (int x = shift; x < shift + 200; ++x)
      m.at(x, y) = (x == shift || x == shift + 199 || y == 0 || y == m.height - 1) ? 100 : 0;
  return m;
}

}  // namespace

TEST(MapMetrics, AMapEqualToTheTruthScoresPerfectly) {
  const core::GridMap t = room();
  const grid::MapMetrics m = grid::compareMaps(t, t, {});
  EXPECT_DOUBLE_EQ(m.precision, 1.0);
  EXPECT_DOUBLE_EQ(m.recall, 1.0);
  EXPECT_DOUBLE_EQ(m.wall_mean, 0.0);
  EXPECT_DOUBLE_EQ(m.wall_p95, 0.0);
  EXPECT_TRUE(m.double_walls.empty());
  EXPECT_DOUBLE_EQ(m.omega, 1.0);
  EXPECT_EQ(m.agree, 200u * 120u);  // every known cell
}

TEST(MapMetrics, OneCellOffsetIsWithinToleranceAndThreeCellsAreNot) {
  const core::GridMap t = room();
  const grid::MapMetrics one = grid::compareMaps(room(1), t, {});
  EXPECT_GT(one.precision, 0.99);
  EXPECT_GT(one.recall, 0.99);
  EXPECT_NEAR(one.wall_p95, 0.05, 1e-6);
  EXPECT_LT(one.omega, 1.0);
  const grid::MapMetrics three = grid::compareMaps(room(3), t, {});
  // Only the horizontal walls still match (minus their ends): the vertical walls are 3 cells off.
  EXPECT_LT(three.precision, 0.8);
  EXPECT_NEAR(three.wall_p95, 0.15, 1e-3);
}

TEST(MapMetrics, ASecondWallBesideAMappedWallIsADoubleWall) {
  const core::GridMap t = room();
  core::GridMap m = room();
  for (int y = 10; y < 110; ++y) m.at(6, y) = 100;  // 0.3 m inside the west wall, 5 m long
  const grid::MapMetrics r = grid::compareMaps(m, t, {});
  ASSERT_EQ(r.double_walls.size(), 1u);
  EXPECT_NEAR(r.double_walls[0].offset, 0.3, 0.01);
  EXPECT_NEAR(r.double_walls[0].length, 5.0, 0.1);
  EXPECT_NEAR(r.double_walls[0].x_min, -2.0 + 6 * 0.05, 1e-9);
  EXPECT_LT(r.precision, 1.0);
}

TEST(MapMetrics, ScatteredFalseWallsAreNotDoubleWalls) {
  const core::GridMap t = room();
  core::GridMap m = room();
  for (int y = 10; y < 110; y += 10) m.at(20 + y / 10, y) = 100;  // isolated cells, no parallel run
  EXPECT_TRUE(grid::compareMaps(m, t, {}).double_walls.empty());
}

TEST(MapMetrics, TheObservedRegionLeavesOutTruthWallsTheMapNeverSaw) {
  const core::GridMap t = room();
  core::GridMap m = room();
  for (int y = 0; y < m.height; ++y)
    for (int x = 100; x < m.width; ++x) m.at(x, y) = -1;  // the east half unseen
  grid::MetricsParams observed, all;
  all.region = "all";
  EXPECT_GT(grid::compareMaps(m, t, observed).recall, 0.99);
  EXPECT_LT(grid::compareMaps(m, t, all).recall, 0.7);
}

TEST(MapMetrics, MapsOfDifferentResolutionOrOffGridOriginsAreRefusedNamingTheMap) {
  const core::GridMap t = room();
  core::GridMap m = room();
  m.resolution = 0.1;
  EXPECT_THROW(grid::compareMaps(m, t, {}, "a.yaml"), core::Error);
  m = room();
  m.origin.x += 0.02;
  try {
    grid::compareMaps(m, t, {}, "a.yaml");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_EQ(e.file(), "a.yaml");
    EXPECT_EQ(e.record(), "origin");
  }
}
