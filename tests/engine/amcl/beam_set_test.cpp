#include "engine/amcl/beam_set.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/amcl/amcl_params.hpp"

namespace adit::amcl {
namespace {

core::LaserScan2D scanOf(int n, float range) {
  core::LaserScan2D s;
  s.angle_min = static_cast<float>(-M_PI / 2);
  s.angle_increment = static_cast<float>(M_PI / (n - 1));
  s.range_min = 0.1f, s.range_max = 80.f;
  s.ranges.assign(static_cast<std::size_t>(n), range);
  return s;
}

}  // namespace

TEST(BeamSelection, ChoosesAmongValidBeamsSoThatAMostlyEmptyScanKeepsItsBudget) {
  core::LaserScan2D s = scanOf(1000, 5.f);
  for (std::size_t i = 0; i < s.ranges.size(); ++i)
    if (i % 10 != 0) s.ranges[i] = std::numeric_limits<float>::quiet_NaN();
  LaserParams p;
  p.max_beams = 60;
  BeamSet b;
  BeamCounts c;
  addScanBeams(s, core::Pose2(), core::Pose2(), core::Pose2(), p, false, b, c);
  // ROS would take every 17th beam and keep only the ~6 that are valid.
  EXPECT_EQ(b.size(), 60u);
  EXPECT_EQ(c.valid, 100u);
  EXPECT_EQ(c.invalid, 900u);
  for (const auto& e : b.ends) EXPECT_NEAR(e.norm(), 5.0, 1e-5);
}

TEST(BeamSelection, FartherThanMaxRangeIsNotUsedByTheLikelihoodFieldButIsAMaxReadingForTheBeamModel) {
  core::LaserScan2D s = scanOf(11, 50.f);
  s.ranges[5] = 3.f;
  LaserParams p;  // max_range 35 m
  BeamSet lf, bm;
  BeamCounts c1, c2;
  addScanBeams(s, core::Pose2(), core::Pose2(), core::Pose2(), p, false, lf, c1);
  addScanBeams(s, core::Pose2(), core::Pose2(), core::Pose2(), p, true, bm, c2);
  EXPECT_EQ(lf.size(), 1u);
  EXPECT_EQ(bm.size(), 11u);
  EXPECT_EQ(std::count(bm.max_reading.begin(), bm.max_reading.end(), true), 10);
}

TEST(BeamSelection, DeskewsEachBeamWithTheBodyPoseAtItsTime) {
  core::LaserScan2D s = scanOf(3, 2.f);  // beams at -90, 0, +90 degrees
  LaserParams p;
  BeamSet b;
  BeamCounts c;
  // The body moved 0.2 m forward during the sweep; the update is at the last beam.
  addScanBeams(s, core::Pose2(0.5, 0, 0), core::Pose2(-0.2, 0, 0), core::Pose2(0, 0, 0), p, false, b, c);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_NEAR(b.ends[0].x(), 0.3, 1e-6);  // first beam: body 0.2 m behind
  EXPECT_NEAR(b.ends[0].y(), -2.0, 1e-6);
  EXPECT_NEAR(b.ends[1].x(), 0.5 - 0.1 + 2.0, 1e-6);
  EXPECT_NEAR(b.ends[2].x(), 0.5, 1e-6);
}

TEST(TiltedBeams, ALevelBodyGivesTheFlatBeams) {
  core::LaserScan2D s = scanOf(7, 4.f);
  LaserParams p;
  BeamSet flat, tilted;
  BeamCounts c1, c2;
  const core::Pose2 mount(0.6, 0, 0.3);
  addScanBeams(s, mount, core::Pose2(-0.1, 0, 0), core::Pose2(), p, false, flat, c1);
  addScanBeams(s, core::makePose3(0.6, 0, 2.8, 0, 0, 0.3), Eigen::Matrix3d::Identity(), core::Pose2(-0.1, 0, 0),
               core::Pose2(), p, false, tilted, c2);
  ASSERT_EQ(flat.size(), tilted.size());
  for (std::size_t i = 0; i < flat.size(); ++i) {
    EXPECT_NEAR((flat.ends[i] - tilted.ends[i]).norm(), 0, 1e-9);
    EXPECT_NEAR((flat.origins[i] - tilted.origins[i]).norm(), 0, 1e-9);
    EXPECT_NEAR(core::wrapAngle(flat.angles[i] - tilted.angles[i]), 0, 1e-9);
    EXPECT_NEAR(flat.ranges[i], tilted.ranges[i], 1e-9);
  }
}

TEST(TiltedBeams, ARolledBodyMovesTheMastTopSidewaysAndShortensTheSidewaysBeamsOnThePlane) {
  core::LaserScan2D s = scanOf(3, 10.f);  // beams to the right, ahead and to the left
  LaserParams p;
  BeamSet b;
  BeamCounts c;
  const double roll = 3 * M_PI / 180;  // rolled to the right: the mast top moves to -y
  const Eigen::Matrix3d tilt = core::rotationFromRpy(roll, 0, 0);
  addScanBeams(s, core::makePose3(0, 0, 2.8, 0, 0, 0), tilt, core::Pose2(), core::Pose2(), p, false, b, c);
  ASSERT_EQ(b.size(), 3u);
  // 2.8 m * sin(3 deg) = 0.147 m sideways, what a flattened pose leaves out.
  EXPECT_NEAR(b.origins[1].y(), -2.8 * std::sin(roll), 1e-9);
  EXPECT_NEAR(b.origins[1].x(), 0, 1e-9);
  EXPECT_NEAR(b.ends[1].x(), 10, 1e-9);  // ahead: only the origin moves
  EXPECT_NEAR(b.ends[1].y(), -2.8 * std::sin(roll), 1e-9);
  // Sideways beams leave the laser's plane at 3 deg: 10 m of range is 10 cos(3 deg) on the map.
  EXPECT_NEAR(b.ranges[0], 10 * std::cos(roll), 1e-9);
  EXPECT_NEAR(b.ends[2].y(), -2.8 * std::sin(roll) + 10 * std::cos(roll), 1e-9);
  EXPECT_NEAR(b.angles[2], M_PI / 2, 1e-6);  // the scan's angles are floats
}

}  // namespace adit::amcl
