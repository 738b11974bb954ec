// A drone's take-off in the middle of a plain roadway: the climb must not start a drift
// along the roadway, where neither the LiDAR nor anything else can see it afterwards
// (issue 8: with loose initial bias and gravity priors this flight drifted 0.19 m).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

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

}  // namespace

TEST(Slam, TakeOffInAPlainRoadwayStartsNoDriftAlongIt) {
  test::TempDir dir;
  core::Progress p;
  sim::simulate(sim::parseScenario(flightFromM200("lio_takeoff", 15), "lio_takeoff.yaml"), dir.file("sim"), p);
  const core::Trajectory truth = io::readTum(dir.file("sim/truth_base_link.tum"));
  lio::SlamParams params;
  params.loop_closure.enabled = false;
  const lio::SlamResult s = lio::runSlam({dir.file("sim/log.bag"), params}, p);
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
// distance) is not met yet by a moving start: 0.43 m after 200 m (tests/bench/lio_start.sh).
TEST(Slam, AFlightAlreadyClimbingWhenTheLogStartsIsFollowedWithoutDiverging) {
  test::TempDir dir;
  core::Progress p;
  // The log starts with the drone already climbing: no still second to average gravity and
  // the gyro bias from.
  sim::simulate(sim::parseScenario(flightFromM200("lio_climbing", 40, "    static_start: 0\n"), "lio_climbing.yaml"),
                dir.file("sim"), p);
  const core::Trajectory truth = io::readTum(dir.file("sim/truth_base_link.tum"));
  lio::SlamParams params;
  params.loop_closure.enabled = false;
  const lio::SlamResult s = lio::runSlam({dir.file("sim/log.bag"), params}, p);
  ASSERT_GT(s.odometry.size(), 200u);
  EXPECT_FALSE(s.static_start);
  EXPECT_NE(lio::slamSummaryText(s).find("the log starts in motion"), std::string::npos);
  EXPECT_LT(worstFromFirstPose(s, truth), 0.5);  // 40 m of flight (0.35 m today; 623 m before)
}
