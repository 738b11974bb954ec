#include "engine/grid/occupancy_mapper.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace adit;
using grid::Ray;

namespace {

grid::MappingParams params() {
  grid::MappingParams p;
  p.resolution = 0.1;
  return p;
}

int cellAt(const core::GridMap& m, double x, double y) {
  const int cx = static_cast<int>(std::floor((x - m.origin.x) / m.resolution));
  const int cy = static_cast<int>(std::floor((y - m.origin.y) / m.resolution));
  return m.inside(cx, cy) ? m.at(cx, cy) : -2;
}

}  // namespace

TEST(OccupancyMapper, AReturnMarksItsCellAndClearsTheCellsBeforeIt) {
  grid::OccupancyMapper m(params());
  m.insert({Ray{{0.05, 0.05}, {2.05, 0.05}, true}});
  const core::GridMap g = m.occupancy();
  EXPECT_EQ(cellAt(g, 2.05, 0.05), 70);                                             // p_hit once
  for (double x = 0.05; x < 2.0; x += 0.1) EXPECT_EQ(cellAt(g, x, 0.05), 40) << x;  // p_miss once
  EXPECT_EQ(cellAt(g, 2.15, 0.05), -1);
  EXPECT_EQ(cellAt(g, 1.0, 0.25), -1);
}

TEST(OccupancyMapper, MaxRangeBeamsClearTheirWholeLengthAndMarkNothing) {
  grid::OccupancyMapper m(params());
  m.insert({Ray{{0.05, 0.05}, {0.05, 3.05}, false}});
  const core::GridMap g = m.occupancy();
  for (double y = 0.05; y <= 3.05; y += 0.1) EXPECT_EQ(cellAt(g, 0.05, y), 40) << y;
  for (auto v : g.cells) EXPECT_LE(v, 40);
}

TEST(OccupancyMapper, RepeatedEvidenceIsClampedAtPMinAndPMax) {
  grid::OccupancyMapper m(params());
  for (int i = 0; i < 50; ++i) m.insert({Ray{{0.05, 0.05}, {1.05, 0.05}, true}});
  const core::GridMap g = m.occupancy();
  EXPECT_EQ(cellAt(g, 1.05, 0.05), 97);
  EXPECT_EQ(cellAt(g, 0.55, 0.05), 12);
}

TEST(OccupancyMapper, ACellChangesOncePerScanAndAReturnWinsOverAPassThrough) {
  grid::OccupancyMapper m(params());
  // Two beams of one scan: one ends in (1.05, 0.05), the other passes through it.
  m.insert({Ray{{0.05, 0.05}, {1.05, 0.05}, true}, Ray{{0.05, 0.05}, {2.05, 0.05}, true}});
  const core::GridMap g = m.occupancy();
  EXPECT_EQ(cellAt(g, 1.05, 0.05), 70);
  EXPECT_EQ(cellAt(g, 0.55, 0.05), 40);  // crossed by both beams, updated once
}

TEST(OccupancyMapper, DiagonalRaysVisitEveryCrossedCellAndTheMapGrowsToNegativeCoordinates) {
  grid::OccupancyMapper m(params());
  m.insert({Ray{{0.05, 0.05}, {-29.97, -19.93}, true}});
  const core::GridMap g = m.occupancy();
  EXPECT_EQ(cellAt(g, -29.97, -19.93), 70);
  // 4-connected traversal: consecutive cells along the ray share an edge.
  int known = 0;
  for (auto v : g.cells) known += v >= 0;
  EXPECT_EQ(known, 300 + 200 + 1);
  EXPECT_NEAR(g.origin.x / g.resolution, std::round(g.origin.x / g.resolution), 1e-9);
  EXPECT_NEAR(g.origin.y / g.resolution, std::round(g.origin.y / g.resolution), 1e-9);
}
