#include "engine/eval/map_accuracy.hpp"

#include <gtest/gtest.h>

#include "engine/core/error.hpp"

using namespace adit;

namespace {

// The true surface: the plane z = 0, sampled every 0.2 m (as sparse as a survey).
core::PointCloud floorSamples() {
  core::PointCloud c;
  for (double x = -5; x <= 5; x += 0.2)
    for (double y = -5; y <= 5; y += 0.2) c.points.emplace_back(static_cast<float>(x), static_cast<float>(y), 0.f);
  return c;
}

}  // namespace

TEST(MapAccuracy, PointsOnTheSurfaceBetweenSamplesHaveNoError) {
  core::PointCloud map;
  for (double x = -4; x <= 4; x += 0.33) map.points.emplace_back(static_cast<float>(x), 0.07f, 0.f);
  const eval::MapAccuracy a = eval::mapAccuracy(map, floorSamples(), eval::Similarity{});
  EXPECT_LT(a.distance.max, 1e-6);  // point-to-plane, not to the nearest sample (up to 0.14 m away)
  EXPECT_DOUBLE_EQ(a.within_10cm, 1.0);
}

TEST(MapAccuracy, ADoubledSurfaceShowsInTheTailAndTheAlignmentIsApplied) {
  core::PointCloud map;
  for (int i = 0; i < 100; ++i)
    map.points.emplace_back(static_cast<float>(-4 + 0.08 * i), 0.5f, i < 80 ? 1.0f : 1.3f);  // 20 % at +0.3 m
  eval::Similarity down;
  down.translation = Eigen::Vector3d(0, 0, -1.0);  // the map's frame sits 1 m above the reference's
  const eval::MapAccuracy a = eval::mapAccuracy(map, floorSamples(), down);
  EXPECT_NEAR(a.distance.median, 0.0, 1e-6);
  EXPECT_NEAR(a.p95, 0.3, 1e-5);
  EXPECT_NEAR(a.within_10cm, 0.8, 1e-12);
}

TEST(MapAccuracy, DistancesAreCappedAndEmptyCloudsAreErrors) {
  core::PointCloud far;
  far.points.emplace_back(0.f, 0.f, 3.f);
  EXPECT_DOUBLE_EQ(eval::mapAccuracy(far, floorSamples(), eval::Similarity{}, 0.5).distance.max, 0.5);
  EXPECT_THROW(eval::mapAccuracy(core::PointCloud{}, floorSamples(), eval::Similarity{}), core::Error);
  EXPECT_THROW(eval::mapAccuracy(far, core::PointCloud{}, eval::Similarity{}), core::Error);
}
