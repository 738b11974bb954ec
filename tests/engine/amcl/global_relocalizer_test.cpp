#include "engine/amcl/global_relocalizer.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "engine/amcl/amcl_params.hpp"
#include "engine/amcl/beam_set.hpp"
#include "tests/engine/amcl/test_world.hpp"

namespace adit::amcl {

TEST(GlobalRelocalizer, FindsTheTruePoseOverTheWholeMapFromOneScan) {
  const core::GridMap map = test::pillarMap();
  LaserParams lp;
  const LikelihoodField field(map, lp);
  RelocalizerParams rp;
  const GlobalRelocalizer reloc(field, rp, 0.1);
  for (const core::Pose2 truth : {core::Pose2(16, 15.5, 0.3), core::Pose2(3, 27, -2.0), core::Pose2(29, 9, 1.6)}) {
    const core::LaserScan2D scan = test::renderScan(field, truth, 0.01, 5);
    BeamSet b;
    BeamCounts c;
    addScanBeams(scan, core::Pose2(), core::Pose2(), core::Pose2(), lp, false, b, c);
    const auto cands = reloc.search(b.ends);
    ASSERT_FALSE(cands.empty());
    // Near a corner of the zone the scan may fit the opposite corner as well: the truth must be
    // among the candidates, with a high score.
    const auto hit = std::find_if(cands.begin(), cands.end(), [&](const Candidate& c) {
      return std::hypot(c.pose.x - truth.x, c.pose.y - truth.y) < 0.15 &&
             std::abs(core::wrapAngle(c.pose.yaw - truth.yaw)) < 1.5 * M_PI / 180;
    });
    ASSERT_NE(hit, cands.end()) << "at " << truth.x << ", " << truth.y;
    EXPECT_GT(hit->score, 0.8);
    EXPECT_GE(hit->score, cands[0].score - 0.05);
    // Other candidates are distinct places.
    for (std::size_t i = 1; i < cands.size(); ++i)
      EXPECT_TRUE((cands[i].pose.translation() - cands[0].pose.translation()).norm() >= 1.0 ||
                  std::abs(core::wrapAngle(cands[i].pose.yaw - cands[0].pose.yaw)) >= 15 * M_PI / 180);
  }
}

TEST(GlobalRelocalizer, FindsNothingForAScanThatFitsNowhere) {
  const core::GridMap map = test::pillarMap();
  const LikelihoodField field(map, LaserParams{});
  RelocalizerParams rp;
  rp.min_score = 0.8;
  const GlobalRelocalizer reloc(field, rp, 0.1);
  std::vector<Eigen::Vector2d> circle;  // a round room of 2 m radius is nowhere in the map
  for (int i = 0; i < 200; ++i) circle.emplace_back(2 * std::cos(i * 0.0314), 2 * std::sin(i * 0.0314));
  EXPECT_TRUE(reloc.search(circle).empty());
}

}  // namespace adit::amcl
