#include "engine/correct/registration.hpp"

#include <gtest/gtest.h>

#include <random>

#include "engine/core/error.hpp"
#include "tests/support/error_text.hpp"

namespace adit::correct {
namespace {

// A 60 m roadway along x, 5 m wide and 4 m high, sampled every 0.1 m with 1 cm noise.
// With `ribs`, steel sets stand 0.15 m off the walls every 4 m (what lets a scan see where
// along the roadway it is) and a cross-cut opens at x = 33.
core::PointCloud roadway(bool ribs, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.f, 0.01f);
  core::PointCloud c;
  auto add = [&](double x, double y, double z) { c.points.emplace_back(x + g(rng), y + g(rng), z + g(rng)); };
  for (double x = 0; x < 60; x += 0.1) {
    const bool rib = ribs && std::fmod(x, 4.0) < 0.3;
    const bool crossCut = ribs && x > 33 && x < 37;
    const double wall = rib ? 2.35 : 2.5;
    for (double t = -2.5; t <= 2.5; t += 0.1) add(x, t, 0), add(x, t, rib ? 3.85 : 4.0);
    for (double z = 0; z <= 4; z += 0.1) {
      if (!crossCut) add(x, -wall, z);
      add(x, wall, z);
    }
  }
  if (ribs)  // the cross-cut's far wall
    for (double y = -8; y < -2.5; y += 0.1)
      for (double z = 0; z <= 4; z += 0.1) add(33, y, z), add(37, y, z);
  return c;
}

// What a LiDAR at `pose` sees: the map's points within 20 m, in the body frame.
std::vector<Eigen::Vector3d> scanAt(const core::PointCloud& world, const core::Pose3& pose) {
  std::vector<Eigen::Vector3d> out;
  const core::Pose3 inv = pose.inverse();
  for (const auto& q : world.points)
    if ((q.cast<double>() - pose.translation()).norm() < 20) out.push_back(inv * q.cast<double>());
  return out;
}

core::Pose3 poseOf(double x, double y, double z, double yawDeg) {
  core::Pose3 T = core::Pose3::Identity();
  T.linear() = Eigen::AngleAxisd(yawDeg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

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

TEST(Registration, RejectsAScanThatLandsOffTheMapAndSaysWhy) {
  const RegistrationParams p;
  const MapIndex map(roadway(true, 1), p, "map.pcd");
  const auto scan = scanAt(roadway(true, 2), poseOf(30, 0, 1.5, 0));
  const RegistrationResult r = registerScan(map, scan, poseOf(130, 40, 1.5, 0), p);
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.reason.find("% of the points matched a map plane"), std::string::npos) << r.reason;
  EXPECT_NEAR(r.pose.translation().x(), 130, 1e-9);  // the prediction is kept
}

TEST(MapIndex, RefusesAnEmptyOrAllNaNMap) {
  const RegistrationParams p;
  core::PointCloud nan;
  nan.points.assign(10, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  EXPECT_EQ(adit::test::errorOf([&] { MapIndex(core::PointCloud{}, p, "m.pcd"); }),
            "m.pcd: the global map has no points");
  EXPECT_EQ(adit::test::errorOf([&] { MapIndex(nan, p, "m.pcd"); }),
            "m.pcd: the global map has no finite point (all NaN or Inf)");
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
