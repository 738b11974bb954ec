// A drone's take-off in the middle of a plain roadway: the climb must not start a drift
// along the roadway, where neither the LiDAR nor anything else can see it afterwards
// (issue 8: with loose initial bias and gravity priors this flight drifted 0.19 m).
#include <gtest/gtest.h>

#include "engine/io/trajectory_file.hpp"
#include "engine/lio/slam.hpp"
#include "engine/sim/simulator.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;

namespace {

const char* kTakeoff = R"(name: lio_takeoff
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
    distance: 15
)";

}  // namespace

TEST(Slam, TakeOffInAPlainRoadwayStartsNoDriftAlongIt) {
  test::TempDir dir;
  core::Progress p;
  sim::simulate(sim::parseScenario(kTakeoff, "lio_takeoff.yaml"), dir.file("sim"), p);
  const core::Trajectory truth = io::readTum(dir.file("sim/truth_base_link.tum"));
  lio::SlamParams params;
  params.loop_closure.enabled = false;
  const lio::SlamResult s = lio::runSlam({dir.file("sim/log.bag"), params}, p);
  ASSERT_GT(s.odometry.size(), 100u);
  // Motion from the first pose, in the first pose's frame: the LIO's frame is levelled with
  // its own heading, the truth's is the roadway's.
  const core::Pose3 lio0 = s.odometry[0].pose, truth0 = *truth.at(s.odometry[0].stamp);
  double worst = 0, climb = 0;
  for (const auto& e : s.odometry.poses()) {
    const auto t = truth.at(e.stamp);
    if (!t) continue;
    const Eigen::Vector3d moved = (truth0.inverse() * *t).translation();
    climb = std::max(climb, moved.z());
    worst = std::max(worst, ((lio0.inverse() * e.pose).translation() - moved).norm());
  }
  EXPECT_GT(climb, 1.5);   // the flight climbs
  EXPECT_LT(worst, 0.06);  // 15 m of flight after the climb
}
