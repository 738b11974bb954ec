// The odometry end to end on short simulated logs: accuracy against ground truth, the
// LiDAR-only mode, and the bad inputs of the issue (no IMU, blocked sensor, time going
// backwards) as clear errors or counted skips.
#include "engine/lio/odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "engine/core/angles.hpp"
#include "engine/core/error.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/bag_writer.hpp"
#include "engine/io/trajectory_file.hpp"
#include "engine/lio/slam.hpp"
#include "engine/sim/simulator.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;

namespace {

const char* kDrive = R"(name: lio_drive
seed: 9
world:
  type: room_and_pillar
vehicle:
  type: lhd
  mission:
    start: [30, 5.5, 0]
    legs:
      - speed_kmh: 8
        waypoints: [[49.5, 5.5], [49.5, 24]]
sensors:
  lidar:
    columns: 256
  lasers_2d: false
output:
  truth_cloud_density: 1
  survey_density: 1
)";

struct Drive {
  test::TempDir dir;
  std::string log;
  core::Trajectory truth;
  Drive() {
    core::Progress p;
    sim::simulate(sim::parseScenario(kDrive, "lio_drive.yaml"), dir.file("sim"), p);
    log = dir.file("sim/log.bag");
    truth = io::readTum(dir.file("sim/truth_front_body.tum"));
  }
};

const Drive& drive() {
  static const Drive d;
  return d;
}

// Largest position error after aligning the first poses (the drift from the start).
double maxDrift(const core::Trajectory& est, const core::Trajectory& truth) {
  const core::Pose3 align = *truth.at(est[0].stamp) * est[0].pose.inverse();
  double worst = 0;
  for (const auto& p : est.poses())
    if (const auto t = truth.at(p.stamp))
      worst = std::max(worst, ((align * p.pose).translation() - t->translation()).norm());
  return worst;
}

// Copies the drive's LiDAR, /tf_static and (if imuShift is set) its IMU shifted in time.
void copyDrive(const std::string& out, std::optional<core::Duration> imuShift) {
  const io::LogReader in(drive().log);
  io::LogWriter w(out);
  std::vector<std::string> topics{"/os_cloud_node/points", "/tf_static"};
  if (imuShift) topics.push_back("/imu");
  io::LogStream s = in.stream(topics);
  while (auto r = s.next()) {
    if (const auto* c = std::get_if<core::LidarScan>(&r->message)) {
      w.write(r->topic, r->receive_time, *c, io::CloudFieldLayout::Ouster);
    } else if (const auto* imu = std::get_if<core::ImuSample>(&r->message)) {
      core::ImuSample m = *imu;
      m.stamp = m.stamp + *imuShift;
      w.write(r->topic, r->receive_time + *imuShift, m);
    } else {
      w.write(r->topic, r->receive_time, std::get<std::vector<core::TransformStamped>>(r->message));
    }
  }
  w.close();
}

}  // namespace

TEST(Slam, LidarInertialOdometryFollowsTheTruthWithinFewCentimetres) {
  core::Progress p;
  lio::SlamParams params;
  params.loop_closure.enabled = false;
  const lio::SlamResult s = lio::runSlam({drive().log, params}, p);
  EXPECT_GT(s.scans.size(), 150u);
  EXPECT_LT(maxDrift(s.odometry, drive().truth), 0.15);  // about 40 m of driving
  EXPECT_NEAR(s.odometry.length(), drive().truth.length(), 0.3);
}

TEST(Slam, LidarOnlyModeWorksWithoutAnImu) {
  core::Progress p;
  lio::SlamParams params;
  params.odometry.use_imu = false;
  params.loop_closure.enabled = false;
  const lio::SlamResult s = lio::runSlam({drive().log, params}, p);
  EXPECT_LT(maxDrift(s.odometry, drive().truth), 0.25);
}

TEST(Slam, AskingForTheImuOfALogWithoutOneIsAClearError) {
  test::TempDir dir;
  copyDrive(dir.file("noimu.bag"), std::nullopt);  // the LiDAR only
  core::Progress p;
  try {
    lio::runSlam({dir.file("noimu.bag"), lio::SlamParams{}}, p);
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("has no sensor_msgs/Imu topic"), std::string::npos) << e.what();
  }
}

TEST(Slam, ImuAndLidarClocksThatDoNotOverlapAreAClearError) {
  test::TempDir dir;
  copyDrive(dir.file("shifted.bag"), core::Duration::fromSeconds(3600));  // the IMU's clock an hour ahead
  core::Progress p;
  try {
    lio::runSlam({dir.file("shifted.bag"), lio::SlamParams{}}, p);
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("do not overlap in time"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/imu"), std::string::npos) << e.what();
  }
}

TEST(Odometry, BlockedScansAndTimeGoingBackwardsAreCountedNotFatal) {
  const io::LogReader log(drive().log);
  const core::TransformTree tree = log.staticTransforms();
  lio::Odometry odo(lio::OdometryParams{}, tree.lookup("imu_link", "os_sensor"), tree.lookup("imu_link", "front_body"));
  io::LogStream s = log.stream({"/os_cloud_node/points", "/imu"});
  std::vector<core::LidarScan> scans;
  std::size_t poses = 0;
  while (auto r = s.next()) {
    if (const auto* imu = std::get_if<core::ImuSample>(&r->message)) {
      odo.addImu(*imu);
      continue;
    }
    core::LidarScan scan = std::get<core::LidarScan>(r->message);
    if (scans.size() == 40) scan.points.resize(50);  // a blocked sensor
    if (odo.addScan(scan)) ++poses;
    scans.push_back(std::get<core::LidarScan>(r->message));
    if (scans.size() == 60) {
      EXPECT_FALSE(odo.addScan(scans[30]));  // an old scan again: time went backwards
    }
    if (scans.size() > 80) break;
  }
  EXPECT_EQ(odo.skipped().too_few_points, 1u);
  EXPECT_EQ(odo.skipped().time_backwards, 1u);
  EXPECT_GT(poses, 60u);
}

// A moving start's first attitudes are carried back from a later one through the gyro
// (LogOdometry::run): each must undo exactly the rotation the gyro, less its bias, measured
// since that stamp.
TEST(Odometry, AttitudesCarriedBackThroughTheGyroUndoTheRotationSinceEachStamp) {
  lio::Odometry odo(lio::OdometryParams{}, core::Pose3::Identity(), core::Pose3::Identity());
  const Eigen::Vector3d rate(0.1, -0.2, 0.5), bias(0.01, 0.0, -0.02);
  for (int i = 0; i <= 400; ++i) {  // 2 s at 200 Hz
    core::ImuSample m;
    m.stamp = core::Stamp::fromSeconds(100.0 + i * 0.005);
    m.angular_velocity = rate + bias;
    m.linear_acceleration = Eigen::Vector3d(0, 0, 9.81);
    odo.addImu(m);
  }
  const core::Stamp at = core::Stamp::fromSeconds(102.0);
  const Eigen::Matrix3d anchor = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const std::vector<core::Stamp> stamps{core::Stamp::fromSeconds(100.5), core::Stamp::fromSeconds(101.2),
                                        core::Stamp::fromSeconds(101.9)};
  const std::vector<Eigen::Matrix3d> back = odo.attitudesBefore(stamps, at, anchor, bias);
  ASSERT_EQ(back.size(), stamps.size());
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    const double since = (at - stamps[i]).seconds();
    const Eigen::Matrix3d expected = anchor * lio::expSO3(-rate * since);
    EXPECT_LT(Eigen::AngleAxisd(expected.transpose() * back[i]).angle(), 1e-9) << "at " << since << " s before";
  }
  // Carried back without the bias, the first stamp is off by about the bias times 1.5 s.
  const double off = Eigen::AngleAxisd((anchor * lio::expSO3(-rate * 1.5)).transpose() *
                                       odo.attitudesBefore(stamps, at, anchor, Eigen::Vector3d::Zero())[0])
                         .angle();
  EXPECT_GT(off, 0.8 * bias.norm() * 1.5);
}

namespace {

// Points every `step` metres on the floor (z 0.1), the roof (z 4.1) and the walls (y +-2.47) of
// a plain roadway along x, from `from` on (a second grid lies between the first's points). No
// surface on a map cell's border, where a point's noise would choose the cell.
std::vector<Eigen::Vector3d> plainRoadway(double step, double from) {
  std::vector<Eigen::Vector3d> out;
  for (double x = -20 + from; x < 20; x += step) {
    for (double y = -2.47 + from; y < 2.47; y += step) {
      out.emplace_back(x, y, 0.1);
      out.emplace_back(x, y, 4.1);
    }
    for (double z = 0.1 + from; z < 4.1; z += step) {
      out.emplace_back(x, -2.47, z);
      out.emplace_back(x, 2.47, z);
    }
  }
  return out;
}

}  // namespace

// The start's poses are re-registered against the map of the flight after them
// (LogOdometry::run): the registration must find the attitude the walls, floor and roof give,
// and leave the direction a plain roadway cannot see (along it) where the guess put it.
TEST(Odometry, RegistrationFindsTheAttitudeAndKeepsTheUnseenAxisAtTheGuess) {
  const lio::OdometryParams params;
  lio::Odometry odo(params, core::Pose3::Identity(), core::Pose3::Identity());
  lio::VoxelMap map(params.map_voxel, params.map_point == "first");
  lio::PlaneMap planes(params.plane_voxel, params.plane_max_points, params.plane_max_thickness);
  const std::vector<Eigen::Vector3d> world = plainRoadway(0.08, 0.0);
  map.insert(world);
  planes.insert(world);

  core::Pose3 truth = core::Pose3::Identity();
  truth.linear() =
      (Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  truth.translation() = Eigen::Vector3d(1.0, 0.3, 1.5);
  std::vector<Eigen::Vector3d> scan;
  int k = 0;
  for (const auto& w : plainRoadway(0.21, 0.037)) {
    if ((w - truth.translation()).norm() > 15) continue;
    const double noise = 0.003 * std::sin(1.7 * ++k);  // a few millimetres, not repeating the grid
    scan.push_back(truth.inverse() * (w + Eigen::Vector3d(0, 0, noise)));
  }
  core::Pose3 guess = truth;
  guess.linear() = truth.linear() * lio::expSO3(Eigen::Vector3d(1, 1, 1).normalized() * core::deg2rad(0.3));
  guess.translation() += Eigen::Vector3d(0.2, 0.04, -0.03);

  lio::UpdateReport report;
  const core::Pose3 found = odo.registerTo(map, planes, scan, guess, report);
  EXPECT_GT(report.matched, 500);
  const double rotationDeg = core::rad2deg(Eigen::AngleAxisd(truth.linear().transpose() * found.linear()).angle());
  EXPECT_LT(rotationDeg, 0.002);  // from 0.3 deg
  const Eigen::Vector3d off = found.translation() - truth.translation();
  EXPECT_LT(std::abs(off.y()), 0.002);
  EXPECT_LT(std::abs(off.z()), 0.002);
  EXPECT_NEAR(off.x(), 0.2, 0.002);  // along the roadway: nothing to see, the guess stays
}
