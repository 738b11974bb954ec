// What the AMCL work needs from the simulator, on one short LHD scenario: logs without
// the 3D LiDAR, a bucket that hides a sector of the front 2D LiDAR while loading, a
// kidnapping (teleport) that the truth sees and the odometry does not, and a seed that
// can be overridden without changing the mission.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/trajectory_file.hpp"
#include "engine/sim/simulation_cache.hpp"
#include "engine/sim/simulator.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
namespace fs = std::filesystem;

namespace {

// Loads 6 m along the main tunnel with the bucket hiding [-45, 45] deg, then is carried
// into the room at x = 70.5 (front axle at (70.5, 30), heading north) and drives 6 m.
const std::string kKidnap = R"(name: kidnap
seed: 5
world:
  type: room_and_pillar
vehicle:
  type: lhd
  mission:
    start: [30, 5.5, 0]
    initial_dwell: 1
    legs:
      - mode: loading
        waypoints: [[36, 5.5]]
        occlude_front: [-45, 45]
        occluder_range: 2.0
        dwell: 1
      - waypoints: [[70.5, 30], [70.5, 36]]
        teleport: true
sensors:
  lidar_3d: false
output:
  truth_cloud_density: 2
  survey_density: 1
  truth_map_resolution: 0.2
)";

struct SimRun {
  test::TempDir dir;
  sim::SimulationSummary summary;
  nlohmann::json manifest;
  explicit SimRun(const sim::Scenario& s) {
    core::Progress p;
    summary = sim::simulate(s, dir.file("out"), p);
    manifest = nlohmann::json::parse(core::readFile(file("manifest.json")));
  }
  std::string file(const std::string& name) const { return dir.file("out/" + name); }
};

const SimRun& kidnapRun() {
  static const SimRun run(sim::parseScenario(kKidnap, "kidnap.yaml"));
  return run;
}

template <class Msg>
std::vector<Msg> messagesOf(const std::string& bag, const std::string& topic) {
  const io::LogReader log(bag);
  io::LogStream s = log.stream({topic});
  std::vector<Msg> out;
  while (auto r = s.next()) out.push_back(std::get<Msg>(r->message));
  return out;
}

double yawOf(const core::Pose3& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

std::string simulateError(const std::string& yaml) {
  test::TempDir dir;
  try {
    core::Progress p;
    sim::simulate(sim::parseScenario(yaml, "s.yaml"), dir.file("out"), p);
  } catch (const core::Error& e) {
    EXPECT_FALSE(fs::exists(dir.file("out"))) << "output written for a bad scenario";
    return e.what();
  }
  return "no error";
}

std::string replaced(std::string s, const std::string& what, const std::string& with) {
  const auto at = s.find(what);
  EXPECT_NE(at, std::string::npos) << what;
  return at == std::string::npos ? s : s.replace(at, what.size(), with);
}

}  // namespace

TEST(SimulatorForLocalization, WithoutThe3DLidarTheLogHasNoPointCloudButEverythingElse) {
  const SimRun& r = kidnapRun();
  const io::LogReader log(r.file("log.bag"));
  EXPECT_TRUE(log.topicsOfKind(io::MessageKind::PointCloud2).empty());
  for (const char* t : {"/scan_front", "/scan_rear", "/imu", "/odom", "/vehicle_mode", "/joint_states",
                        "/ground_truth/front_body", "/ground_truth/rear_body", "/tf_static"})
    EXPECT_TRUE(log.topic(t)) << t;
  EXPECT_NEAR(log.topic("/scan_front")->rate_hz, 25.0, 0.5);
  EXPECT_FALSE(log.staticTransforms().hasFrame("os_sensor"));
  EXPECT_TRUE(log.staticTransforms().hasFrame("laser_front"));
  for (const char* f : {"truth_front_body.tum", "truth_rear_body.tum", "truth_map.yaml", "world_truth.pcd"})
    EXPECT_TRUE(fs::exists(r.file(f))) << f;
  EXPECT_EQ(r.summary.lidar_scans, 0u);
  EXPECT_GT(r.summary.laser_scans, 500u);
  EXPECT_FALSE(r.manifest["sensors"].contains("lidar"));
  EXPECT_EQ(r.manifest["sensors"]["lasers_2d"].size(), 2u);
}

TEST(SimulatorForLocalization, TheBucketHidesTheFrontSectorWithTheOccluderRangeOnlyDuringItsLeg) {
  const SimRun& r = kidnapRun();
  ASSERT_EQ(r.manifest["occlusions"].size(), 1u);
  const auto& o = r.manifest["occlusions"][0];
  EXPECT_EQ(o["topic"], "/scan_front");
  EXPECT_EQ(o["angles_deg"], nlohmann::json({-45.0, 45.0}));
  const double from = o["from"], to = o["to"];
  EXPECT_GT(to - from, 5.0);  // 6 m from standstill plus the 1 s dwell

  std::size_t inside = 0, hidden = 0, outsideNear = 0, after = 0, afterNear = 0;
  double worst = 0;
  for (const auto& scan : messagesOf<core::LaserScan2D>(r.file("log.bag"), "/scan_front")) {
    const double t = scan.stamp.seconds();
    const bool during = t >= from && t + scan.scan_time < to;
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      const double a = (scan.angle_min + static_cast<float>(i) * scan.angle_increment) * 180 / M_PI;
      const float range = scan.ranges[i];
      if (!std::isfinite(range)) continue;             // dropouts
      const bool near = std::abs(range - 2.0) < 0.06;  // 5 sigma of the laser's 0.012 m noise
      if (during && a > -44.9 && a < 44.9) {
        ++inside;
        hidden += near;
        worst = std::max(worst, std::abs(range - 2.0));
      } else if (during && std::abs(a) > 45.1) {
        outsideNear += near;
      } else if (t > to + 1.0 && std::abs(a) < 44.9) {
        ++after;
        afterNear += near;
      }
    }
  }
  ASSERT_GT(inside, 50000u);  // 359 beams x 25 Hz x ~7 s
  EXPECT_EQ(hidden, inside) << "worst deviation " << worst << " m";
  EXPECT_LT(worst, 0.06);
  EXPECT_LT(outsideNear, 50u);  // the tunnel's walls are 5.5 m away and more
  ASSERT_GT(after, 20000u);
  EXPECT_LT(afterNear, after / 100);  // the room ahead after the leg
}

TEST(SimulatorForLocalization, ATeleportJumpsTheTruthButNotTheOdometry) {
  const SimRun& r = kidnapRun();
  ASSERT_EQ(r.manifest["events"].size(), 1u);
  const auto& e = r.manifest["events"][0];
  EXPECT_EQ(e["type"], "teleport");
  EXPECT_EQ(e["leg"], 1);
  const double jump = std::hypot(70.5 - 36.0, 30.0 - 5.5);
  EXPECT_NEAR(e["distance_m"].get<double>(), jump, 0.1);
  EXPECT_NEAR(e["to"]["xyz"][0].get<double>(), 70.5, 1e-6);
  EXPECT_NEAR(e["to"]["rpy_deg"][2].get<double>(), 90.0, 1e-6);
  const double at = e["time"];

  // Truth: one step as long as the jump at the event, else steps of the driving speed.
  const auto truth = io::readTum(r.file("truth_front_body.tum"));
  double biggest = 0, biggestAt = 0, second = 0;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    const double d = (truth.poses()[i].pose.translation() - truth.poses()[i - 1].pose.translation()).head<2>().norm();
    if (d > biggest) {
      second = biggest;
      biggest = d;
      biggestAt = truth.poses()[i].stamp.seconds();
    } else {
      second = std::max(second, d);
    }
  }
  EXPECT_NEAR(biggest, jump, 0.1);
  EXPECT_NEAR(biggestAt, at, 0.021);  // within one 50 Hz truth period
  EXPECT_LT(second, 0.1);

  // Odometry: continuous (steps of at most speed x period) and it heads as before: the
  // truth turned 90 degrees in the jump, the odometry did not turn at all.
  const auto odom = messagesOf<core::OdometrySample>(r.file("log.bag"), "/odom");
  ASSERT_GT(odom.size(), 200u);
  double maxStep = 0, maxTurn = 0;
  for (std::size_t i = 1; i < odom.size(); ++i) {
    maxStep = std::max(maxStep, (odom[i].pose.translation() - odom[i - 1].pose.translation()).norm());
    maxTurn = std::max(maxTurn, std::abs(yawOf(odom[i].pose) - yawOf(odom[i - 1].pose)));
  }
  EXPECT_LT(maxStep, 0.15);  // 2.4 m/s at most, 20 Hz
  EXPECT_LT(maxTurn, 0.01);
  EXPECT_LT(std::abs(yawOf(odom.back().pose)), 0.05);
  // 6 m before and 6 m after the jump: the odometry measured the driving only.
  EXPECT_NEAR(odom.back().pose.translation().x(), 12.0, 0.5);

  // The IMU felt nothing of it either.
  for (const auto& s : messagesOf<core::ImuSample>(r.file("log.bag"), "/imu")) {
    ASSERT_LT(s.linear_acceleration.norm(), 15.0) << s.stamp.seconds();
    ASSERT_LT(s.angular_velocity.norm(), 1.0) << s.stamp.seconds();
  }
}

TEST(SimulatorForLocalization, ATeleportOntoRockIsNamedWithItsLegAndNothingIsWritten) {
  const std::string e = simulateError(replaced(kKidnap, "[[70.5, 30], [70.5, 36]]", "[[60, 17], [60, 20]]"));
  EXPECT_NE(e.find("s.yaml: line 16: key 'vehicle.mission.legs[1]': the teleport puts the vehicle on rock"),
            std::string::npos)
      << e;
  const std::string one = simulateError(replaced(kKidnap, "[[70.5, 30], [70.5, 36]]", "[[70.5, 30]]"));
  EXPECT_NE(one.find("a teleport needs two waypoints"), std::string::npos) << one;
}

TEST(SimulatorForLocalization, AnOccludedSectorOutsideTheFrontViewIsNamedWithItsLine) {
  const auto parseError = [](const std::string& yaml) -> std::string {
    try {
      sim::parseScenario(yaml, "s.yaml");
    } catch (const core::Error& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(parseError(replaced(kKidnap, "[-45, 45]", "[-100, 45]")),
            "s.yaml: line 13: key 'vehicle.mission.legs[0].occlude_front': the sector leaves the front 2D LiDAR's "
            "view [-95, 95] deg");
  EXPECT_EQ(parseError(replaced(kKidnap, "[-45, 45]", "[45, -45]")),
            "s.yaml: line 13: key 'vehicle.mission.legs[0].occlude_front': from_deg must be below to_deg");
  EXPECT_EQ(parseError(replaced(kKidnap, "[-45, 45]", "[-45]")),
            "s.yaml: line 13: key 'vehicle.mission.legs[0].occlude_front': expected [from_deg, to_deg]");
  EXPECT_EQ(parseError(replaced(kKidnap, "occluder_range: 2.0", "occluder_range: 0.2")),
            "s.yaml: line 14: key 'vehicle.mission.legs[0].occluder_range': outside the front 2D LiDAR's range "
            "[min_range, max_range]");
}

TEST(SimulatorForLocalization, ASeedOverrideChangesTheNoiseButNotTheMotion) {
  sim::Scenario s = sim::parseScenario(kKidnap, "kidnap.yaml");
  const std::string key = sim::cacheKey(s);
  s.seed = 6;  // what `adit simulate --seed 6` does
  EXPECT_NE(sim::cacheKey(s), key);
  const SimRun other(s);
  EXPECT_EQ(other.manifest["scenario"]["seed"], 6);

  const auto a = io::readTum(kidnapRun().file("truth_rear_body.tum"));
  const auto b = io::readTum(other.file("truth_rear_body.tum"));
  ASSERT_EQ(a.size(), b.size());
  double planar = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    planar = std::max(planar, (a.poses()[i].pose.translation() - b.poses()[i].pose.translation()).head<2>().norm());
  EXPECT_LT(planar, 1e-4);  // the same mission (only the floor's fine relief follows the seed)

  const auto oa = messagesOf<core::OdometrySample>(kidnapRun().file("log.bag"), "/odom");
  const auto ob = messagesOf<core::OdometrySample>(other.file("log.bag"), "/odom");
  ASSERT_EQ(oa.size(), ob.size());
  EXPECT_GT((oa.back().pose.translation() - ob.back().pose.translation()).norm(), 1e-3);
  const auto sa = messagesOf<core::LaserScan2D>(kidnapRun().file("log.bag"), "/scan_rear");
  const auto sb = messagesOf<core::LaserScan2D>(other.file("log.bag"), "/scan_rear");
  ASSERT_EQ(sa.size(), sb.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < sa[10].ranges.size(); ++i) differ += sa[10].ranges[i] != sb[10].ranges[i];
  EXPECT_GT(differ, sa[10].ranges.size() / 2);
}
