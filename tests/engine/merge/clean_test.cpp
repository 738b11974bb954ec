#include "engine/merge/clean.hpp"

#include <gtest/gtest.h>

using namespace adit;

namespace {
const merge::CellClassifier kCls{merge::CellParams{}};

core::GridMap freeMap(int w, int h) { return core::GridMap(w, h, 0.05, core::Pose2(), 0); }
}  // namespace

TEST(Clean, CloseFillsAOneCellGapInAWall) {
  core::GridMap m = freeMap(20, 10);
  for (int x = 2; x < 18; ++x)
    if (x != 9) m.at(x, 5) = 100;
  const merge::CleanStats st = merge::cleanMap(m, merge::CleanParams{}, kCls);
  EXPECT_EQ(m.at(9, 5), 100);
  EXPECT_EQ(st.closed, 1u);
  EXPECT_EQ(m.at(9, 4), 0);  // the close does not thicken the wall
  EXPECT_EQ(m.at(9, 6), 0);
}

TEST(Clean, DropsOccupiedComponentsSmallerThanThreeCellsAndKeepsThree) {
  core::GridMap m = freeMap(30, 30);
  m.at(5, 5) = 100;                                         // 1 cell
  m.at(15, 5) = 100, m.at(16, 6) = 100;                     // 2 cells, diagonal (8-connected)
  m.at(5, 20) = 100, m.at(6, 20) = 100, m.at(7, 20) = 100;  // 3 cells: kept
  merge::CleanParams p;
  p.close_size = 0;
  const merge::CleanStats st = merge::cleanMap(m, p, kCls);
  EXPECT_EQ(m.at(5, 5), 0);
  EXPECT_EQ(m.at(15, 5), 0);
  EXPECT_EQ(m.at(16, 6), 0);
  EXPECT_EQ(m.at(6, 20), 100);
  EXPECT_EQ(st.components_dropped, 2u);
  EXPECT_EQ(st.dropped, 3u);
}

TEST(Clean, SpeckleInUnknownBecomesUnknownNotFree) {
  core::GridMap m(10, 10, 0.05, core::Pose2());
  m.at(5, 5) = 100;
  merge::cleanMap(m, merge::CleanParams{}, kCls);
  EXPECT_EQ(m.at(5, 5), core::GridMap::kUnknown);
}

TEST(Clean, SizesAreParameters) {
  core::GridMap m = freeMap(30, 10);
  for (int x = 2; x < 28; ++x)
    if (x < 10 || x > 12) m.at(x, 5) = 100;  // a 3-cell gap
  merge::CleanParams p;
  p.close_size = 3;
  merge::cleanMap(m, p, kCls);
  EXPECT_EQ(m.at(11, 5), 0);  // a 3x3 close bridges one cell only
  p.close_size = 5;
  merge::cleanMap(m, p, kCls);
  EXPECT_EQ(m.at(11, 5), 100);
}
