#include "engine/grid/scan_rays.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace adit;

namespace {

core::LaserScan2D scan(std::vector<float> ranges) {
  core::LaserScan2D s;
  s.angle_min = -static_cast<float>(M_PI / 2);
  s.angle_increment = static_cast<float>(M_PI / 2);
  s.time_increment = 0.01f;
  s.range_min = 0.5f;
  s.range_max = 80.f;
  s.ranges = std::move(ranges);
  return s;
}

}  // namespace

TEST(ScanRays, NanAndMinusInfAreSkippedAndCountedAndPlusInfOnlyClears) {
  const float inf = std::numeric_limits<float>::infinity();
  grid::MappingParams p;
  p.max_range = 20;
  std::vector<grid::Ray> rays;
  grid::BeamCounts c;
  grid::scanRays(scan({std::nanf(""), -inf, inf, 0.2f, 5.f}), core::Pose2(), core::Pose2(), p, rays, c);
  EXPECT_EQ(c.non_finite, 2u);
  EXPECT_EQ(c.too_close, 1u);
  EXPECT_EQ(c.max_range, 1u);
  EXPECT_EQ(c.hits, 1u);
  ASSERT_EQ(rays.size(), 2u);
  EXPECT_FALSE(rays[0].hit);
  EXPECT_NEAR(rays[0].end.norm(), 20.0, 1e-9);
  EXPECT_TRUE(rays[1].hit);
}

TEST(ScanRays, EachBeamUsesThePoseInterpolatedOverTheSweep) {
  grid::MappingParams p;
  std::vector<grid::Ray> rays;
  grid::BeamCounts c;
  // Three beams at -90, 0, +90 degrees while the sensor moves 1 m along x.
  grid::scanRays(scan({1.f, 1.f, 1.f}), core::Pose2(0, 0, 0), core::Pose2(1, 0, 0), p, rays, c);
  ASSERT_EQ(rays.size(), 3u);
  EXPECT_NEAR(rays[0].origin.x(), 0.0, 1e-9);
  EXPECT_NEAR(rays[1].origin.x(), 0.5, 1e-9);
  EXPECT_NEAR(rays[2].end.x(), 1.0, 1e-6);
  EXPECT_NEAR(rays[2].end.y(), 1.0, 1e-6);
  EXPECT_EQ(grid::scanEnd(scan({1.f, 1.f, 1.f})).ns, core::Duration::fromSeconds(0.02).ns);
}
