#include "engine/lio/plane_update.hpp"

#include <gtest/gtest.h>

#include "engine/sim/noise.hpp"

using namespace adit::lio;

namespace {

// Points on the inside of a box room, and on a few pillars, so that every direction is observed.
std::vector<Eigen::Vector3d> room(bool pillars, adit::sim::Rng& rng) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 6000; ++i) {
    const double u = rng.uniform(-20, 20), v = rng.uniform(-2.5, 2.5), w = rng.uniform(0, 4);
    switch (i % 4) {
      case 0: p.emplace_back(u, v, 0.0); break;   // floor
      case 1: p.emplace_back(u, v, 4.0); break;   // roof
      case 2: p.emplace_back(u, -2.5, w); break;  // right wall
      default: p.emplace_back(u, 2.5, w); break;  // left wall
    }
  }
  if (pillars)
    for (int i = 0; i < 1500; ++i) p.emplace_back(-15.0 + 10.0 * (i % 4), rng.uniform(-2.5, -1.5), rng.uniform(0, 4));
  return p;
}

}  // namespace

TEST(PlaneUpdate, RecoversAKnownOffsetInAFullyObservedRoom) {
  adit::sim::Rng rng(2);
  const auto world = room(true, rng);
  VoxelMap map(0.25);
  map.insert(world);
  // The scan is the world seen from the true pose (identity); the prior is 12 cm and 1 deg off.
  std::vector<Eigen::Vector3d> scan;
  for (std::size_t i = 0; i < world.size(); i += 3) scan.push_back(world[i] + Eigen::Vector3d(0, 0, -1.5));
  LioState prior;
  prior.p = Eigen::Vector3d(0.08, -0.06, 1.5 + 0.06);
  prior.R = expSO3(Eigen::Vector3d(0, 0, 1.0 * M_PI / 180));
  prior.P = Matrix18::Identity() * 1.0;
  OdometryParams params;
  UpdateReport report;
  const LioState post = planeUpdate(prior, scan, map, nullptr, params, report);
  EXPECT_LT((post.p - Eigen::Vector3d(0, 0, 1.5)).norm(), 0.01);
  EXPECT_LT(logSO3(post.R).norm(), 0.1 * M_PI / 180);
  EXPECT_FALSE(report.degenerate);
  EXPECT_GT(report.matched, 1000);
}

TEST(PlaneUpdate, AFeaturelessCorridorIsDegenerateAlongItsAxisAndKeepsThePrediction) {
  // Exact planes: the map on a 0.1 m grid, the scan at random points of the same walls.
  std::vector<Eigen::Vector3d> grid;
  for (double u = -20; u <= 20; u += 0.1)
    for (double v = -2.5; v <= 2.5; v += 0.1) {
      grid.emplace_back(u, v, 0.0);
      grid.emplace_back(u, v, 4.0);
    }
  for (double u = -20; u <= 20; u += 0.1)
    for (double w = 0; w <= 4; w += 0.1) {
      grid.emplace_back(u, -2.5, w);
      grid.emplace_back(u, 2.5, w);
    }
  VoxelMap map(0.25);
  map.insert(grid);
  adit::sim::Rng rng(3);
  const auto world = room(false, rng);
  std::vector<Eigen::Vector3d> scan;
  for (std::size_t i = 0; i < world.size(); i += 3)
    if (std::abs(world[i].x()) < 15) scan.push_back(world[i] + Eigen::Vector3d(0, 0, -1.5));
  LioState prior;
  prior.p = Eigen::Vector3d(0.3, 0.05, 1.5);  // 30 cm along the axis: no scan can tell
  prior.P = Matrix18::Identity() * 1.0;
  OdometryParams params;
  params.plane_threshold = 0.02;  // exact planes: no neighbour set may straddle a corner
  UpdateReport report;
  const LioState post = planeUpdate(prior, scan, map, nullptr, params, report);
  EXPECT_TRUE(report.degenerate) << report.translation_std << " along " << report.weakest_translation.transpose();
  EXPECT_EQ(report.degenerate_translation, 1);
  EXPECT_GT(std::abs(report.weakest_translation.x()), 0.99);
  EXPECT_NEAR(post.p.x(), 0.3, 1e-6);  // along the axis: the prediction is kept
  EXPECT_NEAR(post.p.y(), 0.0, 0.01);  // across it: corrected
  EXPECT_NEAR(post.p.z(), 1.5, 0.01);
}
