// A drone's take-off in the middle of a plain roadway: the climb must not start a drift
// along the roadway, where neither the LiDAR nor anything else can see it afterwards
// (issue 8: with loose initial bias and gravity priors this flight drifted 0.19 m).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "engine/io/trajectory_file.hpp"
#include "engine/lio/slam.hpp"
#include "engine/sim/simulator.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;

namespace {

// A flight from M200 of a roadway plain for 50 m either side.
std::string flightFromM200(const std::string& name, double distance, const std::string& more = "") {
  return "name: " + name + R"(
seed: 43
world:
  type: coal_roadway
  coal_roadway:
    length: 260
    crosscuts: [150]
vehicle:
  type: drone
  flight:
    takeoff_at: 200
    distance: )" +
         std::to_string(distance) + "\n" + more;
}

// Largest position error of the odometry against the truth, both taken from their first pose.
double worstFromFirstPose(const lio::SlamResult& s, const core::Trajectory& truth, double* climb = nullptr) {
  const core::Pose3 lio0 = s.odometry[0].pose, truth0 = *truth.at(s.odometry[0].stamp);
  double worst = 0;
  for (const auto& e : s.odometry.poses()) {
    const auto t = truth.at(e.stamp);
    if (!t) continue;
    const Eigen::Vector3d moved = (truth0.inverse() * *t).translation();
    if (climb) *climb = std::max(*climb, moved.z());
    worst = std::max(worst, ((lio0.inverse() * e.pose).translation() - moved).norm());
  }
  return worst;
}

// Simulates a flight into dir/sim; returns the truth.
core::Trajectory simulateFlight(const test::TempDir& dir, const std::string& scenario, const std::string& name,
                                core::Progress& p) {
  sim::simulate(sim::parseScenario(scenario, name + ".yaml"), dir.file("sim"), p);
  return io::readTum(dir.file("sim/truth_base_link.tum"));
}

// 40 m from M200 with the drone already climbing when the log starts: no still second to
// average gravity and the gyro bias from.
core::Trajectory simulateClimbingFlight(const test::TempDir& dir, core::Progress& p) {
  return simulateFlight(dir, flightFromM200("lio_climbing", 40, "    static_start: 0\n"), "lio_climbing", p);
}

// `adit slam --no-loops` on dir/sim (startAnchor: odometry.start_anchor, else the default).
lio::SlamResult slamWithoutLoops(const test::TempDir& dir, core::Progress& p,
                                 std::optional<double> startAnchor = std::nullopt) {
  lio::SlamParams params;
  params.loop_closure.enabled = false;
  if (startAnchor) params.odometry.start_anchor = *startAnchor;
  return lio::runSlam({dir.file("sim/log.bag"), params}, p);
}

// Median rotation error of the odometry against the truth, both taken from their first pose:
// how far the first pose's attitude disagrees with the rest of the flight.
double medianRotationFromFirstPoseDeg(const lio::SlamResult& s, const core::Trajectory& truth) {
  const core::Pose3 lio0 = s.odometry[0].pose, truth0 = *truth.at(s.odometry[0].stamp);
  std::vector<double> deg;
  for (const auto& e : s.odometry.poses()) {
    const auto t = truth.at(e.stamp);
    if (!t) continue;
    const Eigen::Matrix3d moved = (truth0.inverse() * *t).linear(), est = (lio0.inverse() * e.pose).linear();
    deg.push_back(Eigen::AngleAxisd(moved.transpose() * est).angle() * 180.0 / M_PI);
  }
  std::nth_element(deg.begin(), deg.begin() + static_cast<std::ptrdiff_t>(deg.size() / 2), deg.end());
  return deg[deg.size() / 2];
}

}  // namespace

TEST(Slam, TakeOffInAPlainRoadwayStartsNoDriftAlongIt) {
  test::TempDir dir;
  core::Progress p;
  const core::Trajectory truth = simulateFlight(dir, flightFromM200("lio_takeoff", 15), "lio_takeoff", p);
  const lio::SlamResult s = slamWithoutLoops(dir, p);
  ASSERT_GT(s.odometry.size(), 100u);
  // Motion from the first pose, in the first pose's frame: the LIO's frame is levelled with
  // its own heading, the truth's is the roadway's.
  double climb = 0;
  const double worst = worstFromFirstPose(s, truth, &climb);
  EXPECT_TRUE(s.static_start);
  EXPECT_GT(climb, 1.5);   // the flight climbs
  EXPECT_LT(worst, 0.06);  // 15 m of flight after the climb
}

// Initialised as if standing, this flight diverged by kilometres (a climb's 0.4 m/s held at
// zero, a gravity 3 % too strong held within 0.003 m/s^2). Issue 21's target (0.1 % of the
// distance) is met by 8 of the 12 climbing starts of tests/bench/lio_start.sh.
TEST(Slam, AFlightAlreadyClimbingWhenTheLogStartsIsFollowedWithoutDiverging) {
  test::TempDir dir;
  core::Progress p;
  const core::Trajectory truth = simulateClimbingFlight(dir, p);
  const lio::SlamResult s = slamWithoutLoops(dir, p);
  ASSERT_GT(s.odometry.size(), 200u);
  EXPECT_FALSE(s.static_start);
  EXPECT_NE(lio::slamSummaryText(s).find("the log starts in motion"), std::string::npos);
  EXPECT_LT(worstFromFirstPose(s, truth), 0.5);  // 40 m of flight (0.34 m today; 623 m before)
}

// The filter's first moving updates meet a map of one or two scans (a climbing start) or of the
// standing ones, with the velocity still uncertain, and turn it by a tenth of a degree or more
// (issue 21). Revised against the map of the flight after them, the first poses agree with it.
TEST(Slam, AClimbingStartsFirstPosesAreRevisedAgainstTheLaterFlight) {
  test::TempDir dir;
  core::Progress p;
  const core::Trajectory truth = simulateClimbingFlight(dir, p);
  const lio::SlamResult revised = slamWithoutLoops(dir, p);
  const lio::SlamResult filtered = slamWithoutLoops(dir, p, 0);  // as filtered
  EXPECT_GT(revised.start_revision.poses, 10u);
  EXPECT_EQ(revised.start_revision.still, 0u);
  EXPECT_EQ(filtered.start_revision.poses, 0u);
  EXPECT_NE(lio::slamSummaryText(revised).find("revised against"), std::string::npos);
  const double revisedDeg = medianRotationFromFirstPoseDeg(revised, truth);
  const double filteredDeg = medianRotationFromFirstPoseDeg(filtered, truth);
  EXPECT_LT(revisedDeg, 0.04);   // 0.015 deg over the 40 m flight
  EXPECT_GT(filteredDeg, 0.10);  // 0.168 deg
}

// A standing start: the climb's first updates turn the filter away from the standing poses.
TEST(Slam, AStandingStartsPosesAreRevisedWithTheFirstMovingOnes) {
  test::TempDir dir;
  core::Progress p;
  const core::Trajectory truth = simulateFlight(dir, flightFromM200("lio_standing", 40), "lio_standing", p);
  const lio::SlamResult revised = slamWithoutLoops(dir, p);
  const lio::SlamResult filtered = slamWithoutLoops(dir, p, 0);
  EXPECT_TRUE(revised.static_start);
  EXPECT_GT(revised.start_revision.still, 5u);  // the poses before the climb
  EXPECT_GT(revised.start_revision.poses, revised.start_revision.still);
  const double revisedDeg = medianRotationFromFirstPoseDeg(revised, truth);
  const double filteredDeg = medianRotationFromFirstPoseDeg(filtered, truth);
  EXPECT_LT(revisedDeg, 0.04);   // 0.020 deg over the 40 m flight
  EXPECT_GT(filteredDeg, 0.06);  // 0.079 deg
}
