#include "engine/amcl/likelihood_field.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/amcl/amcl_params.hpp"

namespace adit::amcl {

TEST(LikelihoodField, DistanceAndProbabilityFollowTheNearestWall) {
  core::GridMap m(100, 100, 0.1, core::Pose2(-5, -5, 0), 0);
  for (int y = 0; y < 100; ++y) m.at(50, y) = 100;  // a wall at x in [0, 0.1)
  m.at(10, 10) = -1;
  LaserParams p;
  const LikelihoodField f(m, p);
  EXPECT_NEAR(f.distance(0.05, 0.0), 0.0, 1e-6);
  EXPECT_NEAR(f.distance(1.05, 0.0), 1.0, 0.01);
  EXPECT_NEAR(f.distance(4.55, 0.0), p.max_occ_dist, 1e-6);  // cut off
  EXPECT_NEAR(f.distance(50, 50), p.max_occ_dist, 1e-6);     // off the map
  const double atWall = p.z_hit + p.z_rand / p.max_range;
  EXPECT_NEAR(f.pzCubed(0.05, 0.0), std::pow(atWall, 3), 1e-6);
  const double at20cm = p.z_hit * std::exp(-0.04 / (2 * p.sigma_hit * p.sigma_hit)) + p.z_rand / p.max_range;
  // Distances are stored in 2 m / 255 steps: log(pz) at 0.2 m is good to about 0.08.
  EXPECT_NEAR(f.logPz(-0.15, 0.0), std::log(at20cm), 0.08);
  EXPECT_EQ(f.state(-3.95, -3.95), CellState::Unknown);
  EXPECT_EQ(f.state(0.05, 1), CellState::Occupied);
  EXPECT_EQ(f.state(2, 1), CellState::Free);
  EXPECT_EQ(f.freeCells().size(), 100u * 100u - 100u - 1u);
}

TEST(LikelihoodField, RayCastStopsAtTheFirstOccupiedCell) {
  core::GridMap m(100, 100, 0.1, core::Pose2(-5, -5, 0), 0);
  for (int y = 0; y < 100; ++y) m.at(80, y) = 100;  // wall at x = 3.0
  const LikelihoodField f(m, LaserParams{});
  EXPECT_NEAR(f.castRay(0, 0, 0, 30), 3.0, 0.05);
  EXPECT_NEAR(f.castRay(0, 0, M_PI / 4, 30), 4.243, 0.05);  // 3 / cos(45 deg)
  EXPECT_EQ(f.castRay(0, 0, M_PI, 30), 30);                 // leaves the map: max range
}

}  // namespace adit::amcl
