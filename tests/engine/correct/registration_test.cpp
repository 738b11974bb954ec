#include "engine/correct/registration.hpp"

#include <gtest/gtest.h>

#include "engine/core/error.hpp"
#include "tests/engine/correct/synthetic_roadway.hpp"
#include "tests/support/error_text.hpp"

namespace adit::correct {
namespace {

using test::poseOf;
using test::roadway;
using test::roofWithSteelSets;
using test::scanAt;

}  // namespace

TEST(Registration, PullsAPredictionOffByDecimetresAndDegreesOntoTheMap) {
  const RegistrationParams p;
  const MapIndex map(roadway(true, 1), p, "map.pcd");
  const core::Pose3 truth = poseOf(30, 0.3, 1.5, 2);
  const auto scan = scanAt(roadway(true, 2), truth);  // the map and the scan have their own noise
  const RegistrationResult r = registerScan(map, scan, poseOf(30.3, 0.1, 1.6, 4), p);
  ASSERT_TRUE(r.accepted) << r.reason;
  EXPECT_LT((r.pose.translation() - truth.translation()).norm(), 0.02);
  EXPECT_LT(Eigen::AngleAxisd(r.pose.linear() * truth.linear().transpose()).angle() * 180 / M_PI, 0.1);
  EXPECT_LE(r.weakest_std, p.accept.min_information);  // every translation direction observed
  EXPECT_GT(r.inlier_share, 0.6);                      // corner cells have no plane
}

TEST(Registration, KeepsThePredictionAlongAFeaturelessRoadwayAndCorrectsTheRest) {
  RegistrationParams p;
  const MapIndex map(roadway(false, 1), p, "map.pcd");
  const core::Pose3 truth = poseOf(30, 0, 1.5, 0);
  const auto scan = scanAt(roadway(false, 2), truth);
  // Off by 0.4 m along the axis (unobservable), 0.2 m sideways and 0.1 m up.
  const core::Pose3 predicted = poseOf(30.4, 0.2, 1.6, 1);
  const RegistrationResult r = registerScan(map, scan, predicted, p);
  ASSERT_TRUE(r.accepted) << r.reason;
  EXPECT_GE(r.unobserved, 1);
  EXPECT_NEAR(std::abs(r.weakest_direction.x()), 1.0, 0.05);
  EXPECT_NEAR(r.pose.translation().x(), 30.4, 0.01);  // not the registration's guess
  EXPECT_NEAR(r.pose.translation().y(), 0.0, 0.02);
  EXPECT_NEAR(r.pose.translation().z(), 1.5, 0.02);
}

TEST(Registration, KeepsTheAxisAndDoesNotJumpFarFromTheMapOrigin) {
  // 800 m from the origin a small rotation about the origin is a large translation; the
  // registration rotates about the body, so keeping the unobserved axis keeps the pose.
  const Eigen::Vector3f far(800, -300, 40);
  RegistrationParams p;
  const MapIndex map(roadway(false, 1, far), p, "map.pcd");
  const core::Pose3 truth = poseOf(830, -300, 41.5, 0);
  const auto scan = scanAt(roadway(false, 2, far), truth);
  const RegistrationResult r = registerScan(map, scan, poseOf(830.4, -299.8, 41.6, 1), p);
  ASSERT_TRUE(r.accepted) << r.reason;
  EXPECT_NEAR(r.pose.translation().x(), 830.4, 0.01);
  EXPECT_NEAR(r.pose.translation().y(), -300.0, 0.02);
  EXPECT_NEAR(r.pose.translation().z(), 41.5, 0.02);
  EXPECT_LT(r.jump, 0.25);
}

TEST(Registration, RejectsAScanThatLandsOffTheMapAndSaysWhy) {
  const RegistrationParams p;
  const MapIndex map(roadway(true, 1), p, "map.pcd");
  const auto scan = scanAt(roadway(true, 2), poseOf(30, 0, 1.5, 0));
  const RegistrationResult r = registerScan(map, scan, poseOf(130, 40, 1.5, 0), p);
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.reason.find("% of the points matched a map plane"), std::string::npos) << r.reason;
  EXPECT_FALSE(r.test.empty());
  EXPECT_NEAR(r.pose.translation().x(), 130, 1e-9);  // the prediction is kept
}

// A scan of the roof with steel sets every metre (the arched section), taken at `truth`,
// registered from `predicted`.
RegistrationResult registerUnderSteelSets(const RegistrationParams& p, const core::Pose3& truth,
                                          const core::Pose3& predicted) {
  const MapIndex map(roofWithSteelSets(1), p, "map.pcd");
  const Eigen::Vector3d sensor = truth.translation();
  return registerScan(map, scanAt(roofWithSteelSets(2, &sensor), truth), predicted, p);
}

TEST(Registration, TheCoarseStepsSlideAlongTheRoadwayDoesNotLeakIntoTheHeight) {
  // Sets every metre repeat within the coarse step's 2 m cells: moved along the roadway freely,
  // it slid metres, and keeping only the observed directions (eigenvectors tilted by a percent)
  // turned 4 m of slide into 4 cm of height.
  RegistrationParams p;
  p.fine.planes = "voxel";
  const core::Pose3 truth = poseOf(20.4, 0.2, 1.5, 3);
  const RegistrationResult r = registerUnderSteelSets(p, truth, poseOf(20.4, 0.25, 1.56, 3.5));
  ASSERT_TRUE(r.accepted) << r.reason;
  EXPECT_NEAR(r.pose.translation().y(), 0.2, 0.01);
  EXPECT_NEAR(r.pose.translation().z(), 1.5, 0.01);
  EXPECT_LT(std::abs(r.proposed.translation().x() - 20.4), 0.05);
}

TEST(Registration, KnnPlanesPlaceTheScanAlongTheRoadwayByItsSteelSets) {
  // 5 cm off along the roadway (a second of odometry drift is far less): the cells see every
  // set alike and keep the prediction there; planes through the nearest survey points see the
  // sets' sides and place the scan. (From farther than half a flange, 6 cm, a scan's set sides
  // meet the neighbouring side of the survey's set: the lock holds only while tracking.)
  RegistrationParams p;
  p.fine.planes = "voxel";
  const core::Pose3 truth = poseOf(20.4, 0.2, 1.5, 3);
  const core::Pose3 predicted = poseOf(20.45, 0.25, 1.56, 3.5);
  const RegistrationResult cells = registerUnderSteelSets(p, truth, predicted);
  ASSERT_TRUE(cells.accepted) << cells.reason;
  EXPECT_GE(cells.unobserved_translations, 1);
  EXPECT_NEAR(cells.pose.translation().x(), 20.45, 0.01);
  p.fine.planes = "knn";
  const RegistrationResult knn = registerUnderSteelSets(p, truth, predicted);
  ASSERT_TRUE(knn.accepted) << knn.reason;
  EXPECT_EQ(knn.unobserved_translations, 0);
  // Within half the prediction's error: the sets' sides are sampled only twice over their 13 cm.
  EXPECT_NEAR(knn.pose.translation().x(), 20.4, 0.025);
  EXPECT_NEAR(knn.pose.translation().y(), 0.2, 0.01);
  EXPECT_NEAR(knn.pose.translation().z(), 1.5, 0.01);
}

TEST(Registration, KnnPlanesKeepThePredictionAlongAFeaturelessRoadway) {
  RegistrationParams p;
  p.fine.planes = "knn";  // (the default)
  const MapIndex map(roadway(false, 1), p, "map.pcd");
  const core::Pose3 truth = poseOf(30, 0, 1.5, 0);
  const RegistrationResult r = registerScan(map, scanAt(roadway(false, 2), truth), poseOf(30.4, 0.2, 1.6, 1), p);
  ASSERT_TRUE(r.accepted) << r.reason;
  EXPECT_GE(r.unobserved_translations, 1);
  EXPECT_NEAR(r.pose.translation().x(), 30.4, 0.01);
  EXPECT_NEAR(r.pose.translation().y(), 0.0, 0.02);
  EXPECT_NEAR(r.pose.translation().z(), 1.5, 0.02);
}

TEST(MapIndex, RefusesAnEmptyOrAllNaNMap) {
  const RegistrationParams p;
  core::PointCloud nan;
  nan.points.assign(10, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  EXPECT_EQ(adit::test::errorOf([&] { MapIndex(core::PointCloud{}, p, "m.pcd"); }),
            "m.pcd: the global map has no points");
  EXPECT_EQ(adit::test::errorOf([&] { MapIndex(nan, p, "m.pcd"); }),
            "m.pcd: the global map has no finite point (all NaN or Inf)");
  // The PCD reader drops non-finite points itself and passes the count on.
  EXPECT_EQ(adit::test::errorOf([&] { MapIndex(core::PointCloud{}, p, "m.pcd", 7); }),
            "m.pcd: the global map has no finite point: all 7 points have a NaN or Inf coordinate");
}

TEST(MapIndex, ASurveyTooSparseForKnnPlanesKeepsTheCellsPlanesAndSaysSo) {
  const RegistrationParams p;  // knn planes
  const core::PointCloud dense = roadway(true, 1);
  const MapIndex kept(dense, p, "map.pcd");
  ASSERT_NE(kept.survey(), nullptr);
  EXPECT_GT(kept.stats().knn_share, 0.8);
  EXPECT_EQ(kept.stats().fine_planes_note, "");
  core::PointCloud sparse;  // every 7th point: about 15 points/m^2, as the simulator's default survey
  for (std::size_t i = 0; i < dense.size(); i += 7) sparse.points.push_back(dense.points[i]);
  const MapIndex cells(sparse, p, "map.pcd");
  EXPECT_EQ(cells.survey(), nullptr);
  EXPECT_LT(cells.stats().knn_share, MapIndex::kMinKnnShare);
  EXPECT_NE(cells.stats().fine_planes_note.find("the survey is too sparse for them"), std::string::npos)
      << cells.stats().fine_planes_note;
}

TEST(MapIndex, WarnsWithTheNumbersWhenTheMapIsTooSparseForItsCells) {
  RegistrationParams p;
  EXPECT_EQ(MapIndex(roadway(true, 1), p, "map.pcd").stats().warning, "");  // 0.1 m sampling suits 1 m cells
  p.fine.voxel = 0.1;
  const MapIndex sparse(roadway(true, 1), p, "map.pcd");
  EXPECT_NE(sparse.stats().warning.find("the map is too sparse for 0.10 m cells"), std::string::npos)
      << sparse.stats().warning;
}

}  // namespace adit::correct
