#include "engine/correct/initial_alignment.hpp"

#include <gtest/gtest.h>

#include "engine/core/error.hpp"
#include "tests/engine/correct/synthetic_roadway.hpp"
#include "tests/support/error_text.hpp"

namespace adit::correct {
namespace {

using test::poseOf;

// The odometry's frame: levelled, but its own origin and heading.
core::Pose3 lioPose() { return poseOf(0, 0, 0, 0); }

struct World {
  CorrectParams params;
  MapIndex map{test::roadway(true, 1), params.registration, "map.pcd"};
  core::PointCloud other = test::roadway(true, 2);
};

}  // namespace

TEST(InitialAlignment, RefinesAGivenPoseDecimetresAndDegreesOff) {
  World w;
  const core::Pose3 truth = poseOf(30, 0.3, 1.5, 2);
  InitialGuess g;
  g.kind = InitialGuess::Kind::Pose;
  g.position = {30.3, 0.1, 1.6};
  g.yaw = 4 * M_PI / 180;
  const InitialAlignment a = alignInitial(w.map, test::scanAt(w.other, truth), lioPose(), g, w.params, "map.pcd");
  EXPECT_EQ(a.method, "pose");
  EXPECT_LT((a.pose.translation() - truth.translation()).norm(), 0.03);
  EXPECT_LT(std::abs(core::yawOf(a.pose) - 2 * M_PI / 180) * 180 / M_PI, 0.2);
}

TEST(InitialAlignment, FindsTheHeadingAndPositionAroundAStartMarker) {
  World w;
  const core::Pose3 truth = poseOf(35.2, -0.4, 0.6, 173);  // facing back down the roadway
  InitialGuess g;
  g.kind = InitialGuess::Kind::Marker;
  g.marker = "M1";
  g.position = {35, 0, 0};
  const InitialAlignment a = alignInitial(w.map, test::scanAt(w.other, truth), lioPose(), g, w.params, "map.pcd");
  EXPECT_EQ(a.method, "marker M1");
  EXPECT_GT(a.candidates, 100u);
  EXPECT_LT((a.pose.translation() - truth.translation()).norm(), 0.05);
  EXPECT_LT(std::abs(core::wrapAngle(core::yawOf(a.pose) - 173 * M_PI / 180)) * 180 / M_PI, 0.3);
}

TEST(InitialAlignment, SearchesTheWholeMapWhenNoStartIsGiven) {
  World w;
  const core::Pose3 truth = poseOf(34.5, 0.5, 1.2, -20);  // the cross-cut makes the place unique
  const InitialAlignment a =
      alignInitial(w.map, test::scanAt(w.other, truth), lioPose(), InitialGuess{}, w.params, "map.pcd");
  EXPECT_EQ(a.method, "search");
  EXPECT_LT((a.pose.translation() - truth.translation()).norm(), 0.05);
  EXPECT_GT(a.score, a.runner_up + w.params.search.min_margin);
}

TEST(InitialAlignment, RefusesAnAmbiguousStartInAFeaturelessRoadway) {
  CorrectParams p;
  const MapIndex map(test::roadway(false, 1), p.registration, "map.pcd");
  const auto scan = test::scanAt(test::roadway(false, 2), poseOf(30, 0, 1.5, 0));
  const std::string e = adit::test::errorOf([&] { alignInitial(map, scan, lioPose(), InitialGuess{}, p, "map.pcd"); });
  EXPECT_NE(e.find("map.pcd: initial alignment: the start is ambiguous"), std::string::npos) << e;
  EXPECT_NE(e.find("give --initial-pose or --initial-marker"), std::string::npos) << e;
}

TEST(InitialAlignment, SaysTheMapMayBeInAnotherUnitWhenTheScanFitsNothing) {
  CorrectParams p;
  core::PointCloud mm = test::roadway(true, 1);
  for (auto& q : mm.points) q *= 1000.f;  // the same survey in millimetres
  const MapIndex map(mm, p.registration, "map_mm.pcd");
  InitialGuess g;
  g.kind = InitialGuess::Kind::Pose;
  g.position = {30, 0, 1.5};
  const std::string e = adit::test::errorOf([&] {
    alignInitial(map, test::scanAt(test::roadway(true, 2), poseOf(30, 0, 1.5, 0)), lioPose(), g, p, "map_mm.pcd");
  });
  EXPECT_NE(e.find("map_mm.pcd: initial alignment: the scan does not fit the map at the initial pose"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("same frame and unit"), std::string::npos) << e;
  EXPECT_NE(e.find("map extent x -25.0..59926.5"), std::string::npos) << e;
  EXPECT_NE(e.find("the map is too sparse for 1.00 m cells"), std::string::npos) << e;
  // A pose outside the map's extent altogether is refused before any registration.
  g.position = {30, 9000, 1.5};
  const std::string outside = adit::test::errorOf([&] {
    alignInitial(map, test::scanAt(test::roadway(true, 2), poseOf(30, 0, 1.5, 0)), lioPose(), g, p, "map_mm.pcd");
  });
  EXPECT_NE(outside.find("the initial pose (30.00, 9000.00, 1.50) lies outside the map"), std::string::npos) << outside;
  EXPECT_NE(outside.find("another frame or unit"), std::string::npos) << outside;
}

TEST(InitialAlignment, RefusesAPoseWhereTheScanDoesNotFitTheMap) {
  World w;
  InitialGuess g;
  g.kind = InitialGuess::Kind::Pose;
  g.position = {30, 0, 1.5};
  g.yaw = M_PI / 2;  // across the roadway
  const std::string e = adit::test::errorOf(
      [&] { alignInitial(w.map, test::scanAt(w.other, poseOf(30, 0, 1.5, 0)), lioPose(), g, w.params, "map.pcd"); });
  EXPECT_NE(e.find("the scan does not fit the map at the initial pose"), std::string::npos) << e;
}

}  // namespace adit::correct

namespace adit::correct {
namespace {

RefinedStart refinedAt(double x, double y, double share, bool axisUnobserved) {
  RefinedStart s;
  s.pose = poseOf(x, y, 1.5, 0);
  s.r.accepted = true;
  s.r.inlier_share = share;
  s.r.unobserved_translations = axisUnobserved ? 1 : 0;
  s.r.weakest_direction = Eigen::Vector3d(-1, 0.01, -0.05);  // along the roadway, rising 3 deg
  return s;
}

}  // namespace

// A refinement that cannot see along the roadway slid there from its candidate: where it lies
// along the roadway from a placed start that matches almost as much, the placed one wins, and
// the slid one is no other place.
TEST(InitialAlignment, ARefinementSlidAlongTheRoadwayGivesWayToThePlacedStartItLiesAlong) {
  SearchParams s;
  RefinedStart slid = refinedAt(14.5, -0.2, 0.776, true);
  slid.pose.translation().z() += 0.73;  // the roadway's grade along the slide
  std::vector<RefinedStart> refined{slid, refinedAt(0, 0, 0.774, false), refinedAt(330, 10, 0.600, true)};
  rankRefinedStarts(refined, s);
  EXPECT_NEAR(refined[0].pose.translation().x(), 0, 1e-9);
  EXPECT_TRUE(slidAlong(refined[1], refined[0], s.distinct));
  EXPECT_FALSE(slidAlong(refined[2], refined[0], s.distinct));  // 10 m across: another roadway

  // A placed start that matches clearly less does not win, nor does one beside the roadway.
  std::vector<RefinedStart> weaker{refinedAt(14.5, -0.2, 0.80, true), refinedAt(0, 0, 0.74, false)};
  rankRefinedStarts(weaker, s);
  EXPECT_NEAR(weaker[0].pose.translation().x(), 14.5, 1e-9);
  std::vector<RefinedStart> beside{refinedAt(14.5, -0.2, 0.776, true), refinedAt(0, 8, 0.774, false)};
  rankRefinedStarts(beside, s);
  EXPECT_NEAR(beside[0].pose.translation().x(), 14.5, 1e-9);
}

}  // namespace adit::correct
