#include "engine/eval/marker_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.hpp"

using namespace adit;
using eval::Marker;
using eval::MarkerTableParams;

namespace {

/// Markers every 100 m on a straight roadway axis starting at `origin` with heading `yaw`.
std::vector<Marker> markersAlong(const Eigen::Vector3d& origin, double yaw, double length = 1000) {
  std::vector<Marker> m;
  const Eigen::Vector3d dir(std::cos(yaw), std::sin(yaw), 0);
  for (int d = 0; d <= length; d += 100) m.push_back({"M" + std::to_string(d), double(d), origin + d * dir});
  return m;
}

/// A drone flight 1.5 m above the axis from chainage `from` to `to` at 1.5 m/s, 10 Hz.
/// `chainage(s)` maps the true chainage to the one the trajectory reports (drift), and
/// `left` adds a lateral offset (positive to the left of the travel direction).
core::Trajectory flight(double from, double to, double yaw, const std::function<double(double)>& chainage,
                        double left = 0, const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) {
  const Eigen::Vector3d dir(std::cos(yaw), std::sin(yaw), 0), l(-std::sin(yaw), std::cos(yaw), 0);
  core::Trajectory t;
  const int n = static_cast<int>(std::lround((to - from) / 0.15));
  for (int i = 0; i <= n; ++i) {
    const double s = from + (to - from) * i / n;
    const Eigen::Vector3d p = origin + chainage(s) * dir + left * l + Eigen::Vector3d(0, 0, 1.5);
    t.push_back({core::Stamp::fromSeconds(500 + 0.1 * i), core::makePose3(p.x(), p.y(), p.z(), 0, 0, yaw)});
  }
  return t;
}

const auto identity = [](double s) { return s; };

}  // namespace

TEST(MarkerTable, StraightRoadwayScaledByOnePerMilleIsOneMetreAheadAtM1000) {
  const auto markers = markersAlong(Eigen::Vector3d::Zero(), 0);
  const auto ref = flight(0, 1000, 0, identity);
  const auto est = flight(0, 1000, 0, [](double s) { return 1.001 * s; });
  const auto table = eval::buildMarkerTable(ref, est, markers, "M0", MarkerTableParams{});
  EXPECT_EQ(table.takeoff_id, "M0");
  ASSERT_EQ(table.rows.size(), 10u);  // M100 .. M1000
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const auto& r = table.rows[k];
    ASSERT_TRUE(r.reached && r.estimated) << r.id;
    EXPECT_NEAR(r.from_takeoff_m, 100.0 * (k + 1), 1e-12);
    EXPECT_NEAR(r.along, 0.001 * r.from_takeoff_m, 1e-6) << r.id;
    EXPECT_NEAR(r.lateral, 0, 1e-9);
    EXPECT_NEAR(r.vertical, 0, 1e-9);
    EXPECT_NEAR(r.norm, std::abs(r.along), 1e-9);
    EXPECT_NEAR(r.pass_offset_m, 0, 1e-9);
  }
  ASSERT_NE(table.last(), nullptr);
  EXPECT_EQ(table.last()->id, "M1000");
  EXPECT_NEAR(table.last()->along, 1.0, 1e-6);
  EXPECT_NEAR(table.last()->norm, 1.0, 1e-6);
  // Table 2: the estimate puts marker M1000 one metre further along.
  EXPECT_LT((table.last()->marker_estimated - Eigen::Vector3d(1001, 0, 0)).norm(), 1e-6);
}

TEST(MarkerTable, TakeoffAtM200MeasuresDriftFromTheTakeoffPose) {
  // The LIO estimate starts at its own identity at take-off and drifts 1 per mille;
  // origin alignment places it on the reference's first pose.
  const auto markers = markersAlong(Eigen::Vector3d::Zero(), 0);
  const auto ref = flight(200, 1000, 0, identity);
  core::Trajectory est;
  for (const auto& p : ref.poses())
    est.push_back({p.stamp, core::makePose3(1.001 * (p.pose.translation().x() - 200), 0, 0, 0, 0, 0)});
  const auto table = eval::buildMarkerTable(ref, est, markers, "M200", MarkerTableParams{});
  ASSERT_EQ(table.rows.size(), 8u);  // M300 .. M1000
  EXPECT_EQ(table.rows.front().id, "M300");
  EXPECT_NEAR(table.rows.front().along, 0.1, 1e-6);
  EXPECT_NEAR(table.last()->along, 0.8, 1e-6);
  EXPECT_NEAR(table.last()->vertical, 0, 1e-9);
  EXPECT_NEAR(table.takeoff_offset_m, 0, 1e-9);

  // Without origin alignment the estimate is taken as it is: 200 m behind, 1.5 m low.
  MarkerTableParams raw;
  raw.origin_align = false;
  const auto t2 = eval::buildMarkerTable(ref, est, markers, "M200", raw);
  EXPECT_NEAR(t2.rows.front().along, -200 + 0.1, 1e-6);
  EXPECT_NEAR(t2.rows.front().vertical, -1.5, 1e-9);
}

TEST(MarkerTable, SignsFollowTheDirectionOfTravelOnATurnedRoadway) {
  // Roadway heading 30 deg, estimate 1 per mille short and 0.2 m to the left.
  const double yaw = M_PI / 6;
  const Eigen::Vector3d origin(1000, -500, 20);
  const auto markers = markersAlong(origin, yaw);
  const auto ref = flight(0, 1000, yaw, identity, 0, origin);
  const auto est = flight(
      0, 1000, yaw, [](double s) { return 0.999 * s; }, 0.2, origin);
  MarkerTableParams p;
  p.origin_align = false;
  const auto table = eval::buildMarkerTable(ref, est, markers, "M0", p);
  ASSERT_NE(table.last(), nullptr);
  EXPECT_NEAR(table.last()->along, -1.0, 1e-6);
  EXPECT_NEAR(table.last()->lateral, 0.2, 1e-6);
  EXPECT_NEAR(table.last()->norm, std::hypot(1.0, 0.2), 1e-6);
}

TEST(MarkerTable, MarkersBeyondTheFlightAreNotReached) {
  const auto markers = markersAlong(Eigen::Vector3d::Zero(), 0);
  const auto ref = flight(0, 450, 0, identity);
  const auto table = eval::buildMarkerTable(ref, ref, markers, "M0", MarkerTableParams{});
  ASSERT_EQ(table.rows.size(), 10u);
  for (const auto& r : table.rows) EXPECT_EQ(r.reached, r.distance_m <= 450) << r.id;
  EXPECT_EQ(table.last()->id, "M400");
}

TEST(MarkerTable, AFlightEndingAtAMarkerReachesIt) {
  const auto markers = markersAlong(Eigen::Vector3d::Zero(), 0);
  const auto table = eval::buildMarkerTable(flight(0, 200, 0, identity), flight(0, 200, 0, identity), markers, "M0",
                                            MarkerTableParams{});
  EXPECT_TRUE(table.rows[1].reached);
  EXPECT_EQ(table.last()->id, "M200");
}

TEST(MarkerTable, AnEstimateEndingEarlyLeavesLaterMarkersWithoutEstimate) {
  const auto markers = markersAlong(Eigen::Vector3d::Zero(), 0);
  const auto ref = flight(0, 1000, 0, identity);
  core::Trajectory est;  // stops at 550 m
  for (const auto& p : ref.poses())
    if (p.pose.translation().x() <= 550) est.push_back(p);
  const auto table = eval::buildMarkerTable(ref, est, markers, "M0", MarkerTableParams{});
  EXPECT_TRUE(table.rows[4].estimated);   // M500
  EXPECT_FALSE(table.rows[5].estimated);  // M600
  EXPECT_TRUE(table.rows[5].reached);
  EXPECT_EQ(table.last()->id, "M500");
}

TEST(MarkerTable, WithoutATakeoffIdTheMarkerNearestTheStartIsUsed) {
  const auto markers = markersAlong(Eigen::Vector3d::Zero(), 0);
  const auto ref = flight(400, 1000, 0, identity);
  const auto table = eval::buildMarkerTable(ref, ref, markers, "", MarkerTableParams{});
  EXPECT_EQ(table.takeoff_id, "M400");
  EXPECT_EQ(table.rows.front().id, "M500");
}

TEST(MarkerTable, UnknownTakeoffMarkerIsAnErrorNamingTheFile) {
  const auto markers = markersAlong(Eigen::Vector3d::Zero(), 0);
  const auto ref = flight(0, 300, 0, identity);
  try {
    eval::buildMarkerTable(ref, ref, markers, "M250", MarkerTableParams{}, "run/manifest.json");
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.file(), "run/manifest.json");
    EXPECT_NE(std::string(e.what()).find("M250"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("M0, M100"), std::string::npos) << e.what();
  }
  EXPECT_THROW(eval::buildMarkerTable(ref, ref, markers, "M1000", MarkerTableParams{}), core::Error);  // none ahead
  EXPECT_THROW(eval::buildMarkerTable(ref, ref, {}, "M0", MarkerTableParams{}), core::Error);
}

TEST(MarkerTable, OffsetPutsTheEstimateOnTheReferenceClock) {
  const auto markers = markersAlong(Eigen::Vector3d::Zero(), 0);
  const auto ref = flight(0, 1000, 0, identity);
  const auto drifting = flight(0, 1000, 0, [](double s) { return 1.001 * s; });
  core::Trajectory est;  // the estimate's clock runs 2 s behind
  for (const auto& p : drifting.poses()) est.push_back({p.stamp - core::Duration::fromSeconds(2), p.pose});
  MarkerTableParams p;
  p.offset = 2;
  EXPECT_NEAR(eval::buildMarkerTable(ref, est, markers, "M0", p).last()->along, 1.0, 1e-6);
  p.origin_align = false;
  EXPECT_NEAR(eval::buildMarkerTable(ref, est, markers, "M0", p).last()->along, 1.0, 1e-6);
}
