#include "engine/merge/map_merger.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "engine/core/angles.hpp"
#include "engine/grid/map_metrics.hpp"
#include "tests/engine/merge/test_zone.hpp"
#include "tests/support/error_text.hpp"

using namespace adit;

namespace {

struct Update {
  core::GridMap b;
  core::Pose2 truth;  // A_from_B
};

// The update drive after blast k: from 14 m before the new face into it, mapping 14 m around
// a point 4 m before the face.
Update updateAfter(int k) {
  Eigen::Vector2d face, dir;
  test::blastFace(k, face, dir);
  const Eigen::Vector2d s = face - 14 * dir;
  Update u;
  u.truth = core::Pose2(s.x(), s.y(), std::atan2(dir.y(), dir.x()));
  test::Damage d;
  d.seed = static_cast<unsigned>(k);
  u.b = test::updateMap(test::zoneTruth(k), face - 4 * dir, u.truth, d);
  return u;
}

}  // namespace

// The paper's six updates (figures 19-25) on the simulated zone: each update map is aligned
// from a localization up to 1 m / 5 degrees off and merged into the current map. The result
// must match the true final map, and every cell no update observed must still be A's.
TEST(MapMerger, SixUpdatesMatchTheTrueFinalMapAndLeaveTheRestOfAUntouched) {
  const core::GridMap& a = test::zoneTruth(0);
  const double errors[6][3] = {{1, 0, 5}, {-0.7, 0.7, -5}, {0, -1, 3}, {0.5, 0.5, -4}, {-1, 0, 2}, {0.3, -0.9, 5}};
  const merge::MapMerger merger;
  core::GridMap c = a;
  std::vector<std::vector<bool>> observed;  // per update, on that update's output frame
  std::vector<merge::Frame> frames;
  for (int k = 1; k <= 6; ++k) {
    const Update u = updateAfter(k);
    const auto& e = errors[k - 1];
    const merge::MergeResult r = merger.merge(c, u.b, u.truth * core::Pose2(e[0], e[1], e[2] * core::kRadPerDeg));
    ASSERT_FALSE(r.refused) << "update " << k << ": " << r.reason;
    const double dxy = std::hypot(r.alignment.a_from_b.x - u.truth.x, r.alignment.a_from_b.y - u.truth.y);
    const double dyaw = std::abs(std::remainder(r.alignment.a_from_b.yaw - u.truth.yaw, 2 * M_PI)) / core::kRadPerDeg;
    EXPECT_LT(dxy, 0.05) << "update " << k;
    EXPECT_LT(dyaw, 0.2) << "update " << k;
    EXPECT_EQ(r.merge.kept_differing, 0u);
    ASSERT_GE(r.diff.regions.size(), 1u) << "update " << k << " found no change";
    if (std::getenv("ADIT_MERGE_VERBOSE"))
      std::printf(
          "update %d: dx %.4f dy %.4f error %.4f m %.4f deg, correlation %.3f, omega %.4f, wall omega %.3f, %zu "
          "region(s) "
          "%.1f m^2, %.3f s\n",
          k, r.alignment.a_from_b.x - u.truth.x, r.alignment.a_from_b.y - u.truth.y, dxy, dyaw, r.alignment.correlation,
          r.diff.overlap_omega, r.diff.wall_omega, r.diff.regions.size(), r.diff.changed_area, r.seconds);
    std::vector<bool> obs(r.c.cells.size());
    for (std::size_t i = 0; i < obs.size(); ++i) obs[i] = r.b_on_frame.cells[i] >= 0;
    observed.push_back(std::move(obs));
    frames.push_back(r.frame);
    c = r.c;
  }
  grid::MetricsParams mp;
  mp.region = "all";
  const grid::MapMetrics before = grid::compareMaps(a, test::zoneTruth(6), mp);
  const grid::MapMetrics after = grid::compareMaps(c, test::zoneTruth(6), mp);
  if (std::getenv("ADIT_MERGE_VERBOSE"))
    std::printf(
        "against the true final map: A %.4f m mean wall distance (recall %.3f), C %.4f m = %.2f cells "
        "(recall %.3f, p95 %.3f m)\n",
        before.wall_mean, before.recall, after.wall_mean, after.wall_mean / after.resolution, after.recall,
        after.wall_p95);
  EXPECT_LT(after.wall_mean / after.resolution, 1.5);
  EXPECT_GT(after.recall, before.recall);  // the new headings are in C

  // The unchanged part: every cell of C that no update observed is A's, bit for bit.
  std::size_t checked = 0, differing = 0;
  const double res = c.resolution;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      const double wx = c.origin.x + (x + 0.5) * res, wy = c.origin.y + (y + 0.5) * res;
      bool seen = false;
      for (std::size_t k = 0; k < frames.size() && !seen; ++k) {
        const int i = static_cast<int>(std::floor((wx - frames[k].x0) / res)),
                  j = static_cast<int>(std::floor((wy - frames[k].y0) / res));
        if (i >= 0 && j >= 0 && i < frames[k].width && j < frames[k].height)
          seen = observed[k][static_cast<std::size_t>(j) * frames[k].width + i];
      }
      if (seen) continue;
      const int ax = static_cast<int>(std::floor((wx - a.origin.x) / res)),
                ay = static_cast<int>(std::floor((wy - a.origin.y) / res));
      const std::int8_t av = a.inside(ax, ay) ? a.at(ax, ay) : core::GridMap::kUnknown;
      ++checked;
      differing += c.at(x, y) != av;
    }
  EXPECT_GT(checked, c.cells.size() / 2);
  EXPECT_EQ(differing, 0u);
}

TEST(MapMerger, BadInputIsAnErrorNamingTheMapAndNothingIsMerged) {
  const core::GridMap& a = test::zoneTruth(0);
  const Update u = updateAfter(1);
  const merge::MapMerger merger;
  core::GridMap noWalls = u.b;
  for (auto& v : noWalls.cells)
    if (v == 100) v = 0;
  std::string e = test::errorOf([&] { merger.merge(a, noWalls, u.truth, "A.yaml", "B.yaml"); });
  EXPECT_NE(e.find("B.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("occupied cells"), std::string::npos) << e;
  e = test::errorOf([&] { merger.merge(a, u.b, core::Pose2(-300, 40, 0), "A.yaml", "B.yaml"); });
  EXPECT_NE(e.find("entirely outside"), std::string::npos) << e;
  e = test::errorOf([&] { merger.merge(core::GridMap(), u.b, u.truth, "A.yaml", "B.yaml"); });
  EXPECT_NE(e.find("A.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("empty"), std::string::npos) << e;
}

TEST(MapMerger, ATenMetreErrorIsRefusedWithTheReasonAndNoMap) {
  const Update u = updateAfter(1);
  const merge::MergeResult r = merge::MapMerger().merge(test::zoneTruth(0), u.b, u.truth * core::Pose2(10, 0, 0));
  EXPECT_TRUE(r.refused);
  EXPECT_FALSE(r.reason.empty());
  EXPECT_TRUE(r.c.cells.empty());
}

TEST(MapMerger, AnUpdateAtACoarserResolutionIsReGriddedOntoA) {
  const Update u = updateAfter(1);
  // B at 7 cm (does not divide 5 cm): sampled down from the 5 cm update map.
  merge::Frame f{0.07, u.b.origin.x, u.b.origin.y, static_cast<int>(u.b.width * 0.05 / 0.07),
                 static_cast<int>(u.b.height * 0.05 / 0.07)};
  const core::GridMap b7 = merge::resample(u.b, core::Pose2(), f, merge::CellClassifier{merge::CellParams{}});
  const merge::MergeResult r =
      merge::MapMerger().merge(test::zoneTruth(0), b7, u.truth * core::Pose2(0.5, 0, 2 * core::kRadPerDeg));
  ASSERT_FALSE(r.refused) << r.reason;
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("do not divide"), std::string::npos);
  EXPECT_DOUBLE_EQ(r.c.resolution, 0.05);
  EXPECT_LT(std::hypot(r.alignment.a_from_b.x - u.truth.x, r.alignment.a_from_b.y - u.truth.y), 0.07);
}

TEST(MapMerger, TheMergedMapPlacesItsBeamsAsTheCurrentMapDid) {
  const Update u = updateAfter(1);
  core::GridMap a = test::zoneTruth(0), b = u.b;
  a.beam_placement = "flat", b.beam_placement = "tilted";
  const merge::MergeResult r = merge::MapMerger().merge(a, b, u.truth);
  ASSERT_FALSE(r.refused) << r.reason;
  EXPECT_EQ(r.c.beam_placement, "flat");
}
