#include "engine/merge/map_diff.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include "engine/merge/regrid.hpp"

#include "tests/engine/merge/paint.hpp"
#include "tests/engine/merge/test_zone.hpp"

using namespace adit;
using test::paintRooms;

namespace {
const merge::CellClassifier kCls{merge::CellParams{}};
// A 10 m x 6 m room with a 3 m wide heading on its north side, 1 m deep.
const std::vector<test::Rect> kRoom = {{2, 2, 12, 8}, {5, 8, 8, 9}};
}  // namespace

TEST(MapDiff, TheBlastedHeadingIsOneRegionWithItsAreaAndBoundingBox) {
  const core::GridMap a = paintRooms(kRoom, 16, 16);
  // After the blast the heading reaches y = 13 (4 m more); B observed only y > 5.
  core::GridMap b = paintRooms({{2, 2, 12, 8}, {5, 8, 8, 13}}, 16, 16);
  for (int y = 0; y < b.height; ++y)
    for (int x = 0; x < b.width; ++x)
      if ((y + 0.5) * b.resolution < 5) b.at(x, y) = core::GridMap::kUnknown;
  const merge::MapDiff d = merge::diffMaps(a, b, merge::DiffParams{}, kCls);
  ASSERT_EQ(d.regions.size(), 1u);
  const auto& r = d.regions[0];
  // New ground 3 m x 4 m, the old face opened, the new side walls and face: about 12.9 m^2.
  EXPECT_NEAR(r.area, 3.0 * 4.0 + 2 * 4 * 0.05 + 3.1 * 0.05, 0.6);
  EXPECT_NEAR(r.x_min, 5 - 0.05, 0.11);
  EXPECT_NEAR(r.x_max, 8 + 0.05, 0.11);
  EXPECT_NEAR(r.y_min, 9 - 0.05, 0.11);
  EXPECT_NEAR(r.y_max, 13 + 0.05, 0.11);
  EXPECT_GT(r.new_free, 3000u);
  EXPECT_GT(r.opened, 40u);  // the old face, 3 m of wall
  EXPECT_GT(r.new_walls, 150u);
  // The outline goes round the region (cell centres inside the box).
  ASSERT_GE(r.polygon.size(), 4u);
  for (const auto& q : r.polygon) {
    EXPECT_GE(q.x(), r.x_min);
    EXPECT_LE(q.x(), r.x_max);
    EXPECT_GE(q.y(), r.y_min);
    EXPECT_LE(q.y(), r.y_max);
  }
  EXPECT_GT(d.overlap_omega, 0.99);
}

TEST(MapDiff, WallsSeenOneCellOffAreNoiseNotAChange) {
  const core::GridMap a = paintRooms(kRoom, 16, 16);
  const core::GridMap b = paintRooms({{2.05, 2, 12.05, 8}, {5.05, 8, 8.05, 9}}, 16, 16);  // one cell east
  const merge::MapDiff d = merge::diffMaps(a, b, merge::DiffParams{}, kCls);
  EXPECT_GT(d.changed_cells, 200u);
  EXPECT_EQ(d.regions.size(), 0u);
  EXPECT_GT(d.overlap_omega, 0.95);
}

TEST(MapDiff, OmegaOnTheOverlapDropsWhenTheUpdateIsMisaligned) {
  const core::GridMap& a = test::zoneTruth(0);
  Eigen::Vector2d face, dir;
  test::blastFace(1, face, dir);
  const Eigen::Vector2d s = face - 14 * dir;
  const core::Pose2 truth(s.x(), s.y(), std::atan2(dir.y(), dir.x()));
  const core::GridMap b = test::updateMap(test::zoneTruth(1), face - 4 * dir, truth);
  const auto omegaAt = [&](const core::Pose2& err) {
    const core::Pose2 T = truth * err;
    const merge::Frame f = merge::unionFrame(a, b, T);
    core::GridMap bOn = merge::resample(b, T, f, kCls);
    const merge::MapDiff d = merge::diffMaps(merge::placeOnFrame(a, f), bOn, merge::DiffParams{}, kCls);
    std::printf("omega %.4f wall omega %.4f\n", d.overlap_omega, d.wall_omega);
    return d.wall_omega;
  };
  const double good = omegaAt(core::Pose2()), small = omegaAt(core::Pose2(0.05, 0, 0.2 * M_PI / 180));
  const double off = omegaAt(core::Pose2(0.5, 0, 0)), bad = omegaAt(core::Pose2(1, 0.5, 5 * M_PI / 180));
  std::printf("wall omega: aligned %.4f, 1 cell / 0.2 deg off %.4f, 0.5 m off %.4f, 1 m + 5 deg off %.4f\n", good,
              small, off, bad);
  EXPECT_GT(good, 0.9);
  EXPECT_GT(small, 0.9);
  EXPECT_LT(off, merge::AlignParams{}.min_wall_omega);
  EXPECT_LT(bad, merge::AlignParams{}.min_wall_omega);
}
