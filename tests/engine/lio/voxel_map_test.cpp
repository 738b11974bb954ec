#include "engine/lio/voxel_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "engine/sim/noise.hpp"

using adit::lio::VoxelMap;

TEST(VoxelMap, NearestNeighboursMatchABruteForceSearch) {
  adit::sim::Rng rng(1);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 5000; ++i) pts.emplace_back(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-2, 2));
  VoxelMap map(0.25);
  map.insert(pts);
  const std::vector<Eigen::Vector3d> kept = map.points();
  std::array<Eigen::Vector3d, VoxelMap::kMaxNeighbours> nb;
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector3d query(rng.uniform(-9, 9), rng.uniform(-9, 9), rng.uniform(-1.5, 1.5));
    const int n = map.nearest(query, 5, 0.25, nb);
    std::vector<double> d;
    for (const auto& p : kept) d.push_back((p - query).norm());
    std::sort(d.begin(), d.end());
    const int within = static_cast<int>(std::count_if(d.begin(), d.end(), [](double x) { return x <= 0.25; }));
    // Points within one cell size are always among the 27 cells searched.
    ASSERT_EQ(n, std::min(5, within));
    for (int i = 0; i < n; ++i)
      EXPECT_NEAR((nb[static_cast<std::size_t>(i)] - query).norm(), d[static_cast<std::size_t>(i)], 1e-12);
  }
}

TEST(VoxelMap, KeepsOnePointPerCellAndForgetsFarRegions) {
  VoxelMap map(0.5);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 100; ++i) pts.emplace_back(0.1 + 0.001 * i, 0.1, 0.1);  // all in one cell
  for (int i = 0; i < 400; ++i) pts.emplace_back(100.0 + 0.5 * i, 0.0, 0.0);
  map.insert(pts);
  EXPECT_EQ(map.size(), 401u);
  EXPECT_EQ(map.removeFarFrom(Eigen::Vector3d::Zero(), 50.0), 400u);
  EXPECT_EQ(map.size(), 1u);
  // The survivor is the cell's first point.
  EXPECT_DOUBLE_EQ(map.points().front().x(), 0.1);
}
