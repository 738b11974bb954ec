#include "engine/lio/plane_map.hpp"

#include <gtest/gtest.h>

#include "engine/sim/noise.hpp"

using adit::lio::PlaneMap;
using adit::lio::VoxelPlane;

TEST(PlaneMap, ACellFitsItsPlaneFromAllItsPointsWhereverTheQueryLies) {
  adit::sim::Rng rng(3);
  // A wall x = 0.2 (+- 1 cm) through the cell [0, 0.5)^3.
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 200; ++i)
    pts.emplace_back(0.2 + 0.01 * rng.gaussian(), rng.uniform(0.0, 0.5), rng.uniform(0.0, 0.5));
  PlaneMap map(0.5, 1000, 0.05);
  map.insert(pts);
  const VoxelPlane* a = map.planeAt({0.2, 0.1, 0.1});
  const VoxelPlane* b = map.planeAt({0.3, 0.4, 0.45});
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a, b);  // the same plane: it does not follow the query
  EXPECT_NEAR(std::abs(a->normal.x()), 1.0, 1e-3);
  EXPECT_NEAR(std::abs(a->normal.dot(Eigen::Vector3d(0.2, 0.25, 0.25)) + a->offset), 0.0, 0.003);
  EXPECT_NEAR(a->thickness, 0.01, 0.003);
  EXPECT_EQ(a->points, 200);
  EXPECT_EQ(map.planeAt({0.7, 0.1, 0.1}), nullptr);  // an empty cell
}

TEST(PlaneMap, CornersLinesAndSparseCellsHaveNoPlane) {
  std::vector<Eigen::Vector3d> corner, line, sparse;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      corner.emplace_back(0.05, 0.05 * i, 0.05 * j);  // two walls meeting in the cell
      corner.emplace_back(0.05 * i, 0.05, 0.05 * j);
    }
  for (int i = 0; i < 50; ++i) line.emplace_back(1.0 + 0.01 * i, 0.2, 0.2);  // one scan ring
  for (int i = 0; i < 5; ++i) sparse.emplace_back(2.1, 0.1 * i, 0.05 * i);
  PlaneMap map(0.5, 1000, 0.05);
  map.insert(corner);
  map.insert(line);
  map.insert(sparse);
  EXPECT_EQ(map.planeAt({0.1, 0.1, 0.1}), nullptr);
  EXPECT_EQ(map.planeAt({1.2, 0.2, 0.2}), nullptr);
  EXPECT_EQ(map.planeAt({2.1, 0.1, 0.1}), nullptr);
}

TEST(PlaneMap, ASettledCellStopsAccumulatingAndFarCellsAreForgotten) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) pts.emplace_back(0.02 * i, 0.02 * j, 0.1);
  PlaneMap map(0.5, 100, 0.05);
  map.insert(pts);
  map.insert({{0.3, 0.3, 0.45}});  // ignored: the cell has its 100 points
  const VoxelPlane* p = map.planeAt({0.1, 0.1, 0.1});
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->points, 100);
  EXPECT_NEAR(std::abs(p->normal.z()), 1.0, 1e-9);
  map.insert({{100.1, 0.1, 0.1}});
  EXPECT_EQ(map.size(), 2u);
  EXPECT_EQ(map.removeFarFrom(Eigen::Vector3d::Zero(), 50.0), 1u);
  EXPECT_EQ(map.size(), 1u);
}
