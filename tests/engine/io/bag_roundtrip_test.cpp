// Written with LogWriter, read back with LogReader: every message type, every cloud layout,
// every compression; stream order, topic summaries and the atomic writer.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>
#include <thread>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/bag_writer.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using namespace adit::io;
using core::Stamp;

namespace {

const Stamp kT0 = Stamp::fromSecNsec(1700000000, 123456789);
Stamp at(double s) { return kT0 + core::Duration::fromSeconds(s); }

core::LidarScan makeScan(std::uint32_t rows, std::uint32_t cols, Stamp stamp) {
  core::LidarScan s;
  s.stamp = stamp;
  s.frame_id = "os_sensor";
  s.height = rows;
  s.width = cols;
  for (std::uint32_t r = 0; r < rows; ++r) {
    for (std::uint32_t c = 0; c < cols; ++c) {
      core::LidarPoint p;
      p.position = Eigen::Vector3f(1.0f + 0.25f * c, -2.0f + 0.5f * r, 0.125f * (r + c) - 1.f);
      p.intensity = 10.f * r + c + 0.5f;
      p.ring = static_cast<std::uint16_t>(r);
      p.time_offset = 0.0001f * c;  // the first column fires at the stamp
      s.points.push_back(p);
    }
  }
  return s;
}

core::ImuSample makeImu(Stamp t, bool orientation) {
  core::ImuSample m;
  m.stamp = t;
  m.frame_id = "imu_link";
  m.has_orientation = orientation;
  if (orientation) m.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  m.angular_velocity = {0.01, -0.02, 0.3};
  m.linear_acceleration = {0.1, 0.2, 9.81};
  return m;
}

core::LaserScan2D makeLaser(Stamp t) {
  core::LaserScan2D s;
  s.stamp = t;
  s.frame_id = "laser_front";
  s.angle_min = -1.6580628f;  // -95 deg
  s.angle_max = 1.6580628f;
  s.angle_increment = 0.0043633231f;  // 0.25 deg
  s.time_increment = 1e-5f;
  s.scan_time = 0.04f;
  s.range_min = 0.5f;
  s.range_max = 80.f;
  for (int i = 0; i < 761; ++i) s.ranges.push_back(1.f + 0.01f * i);
  s.ranges[3] = std::numeric_limits<float>::quiet_NaN();
  s.ranges[4] = std::numeric_limits<float>::infinity();
  s.intensities.assign(761, 7.5f);
  return s;
}

core::OdometrySample makeOdom(Stamp t) {
  core::OdometrySample o;
  o.stamp = t;
  o.frame_id = "odom";
  o.child_frame_id = "base_link";
  o.pose = core::makePose3(1.5, -2.25, 0.125, 0.01, -0.02, 0.7);
  o.twist << 1.0, 0.1, 0, 0, 0, 0.05;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      o.pose_covariance(r, c) = r * 6 + c;  // asymmetric: catches a transposition
      o.twist_covariance(r, c) = 100 + r - c;
    }
  }
  return o;
}

std::vector<core::TransformStamped> makeTfs(Stamp t) {
  return {{t, "base_link", "os_sensor", core::makePose3(0.5, 0, 2.0, 0, 0, 0.1)},
          {t, "base_link", "laser_front", core::makePose3(1.5, 0.1, 0.5, 0.01, 0.02, 0.03)}};
}

core::JointStateSample makeJoints(Stamp t) {
  core::JointStateSample j;
  j.stamp = t;
  j.names = {"articulation", "boom"};
  j.positions = {0.05, -0.25};
  j.velocities = {0.01, 0.0};
  return j;
}

/// The first record of `topic`, as T.
template <class T>
T first(const LogReader& reader, const std::string& topic) {
  LogStream s = reader.stream({topic});
  auto r = s.next();
  if (!r) throw std::runtime_error("no message on " + topic);
  return std::get<T>(r->message);
}

void expectPoseNear(const core::Pose3& a, const core::Pose3& b) {
  EXPECT_TRUE(a.matrix().isApprox(b.matrix(), 1e-12)) << a.matrix() << "\nvs\n" << b.matrix();
}

/// Every message type once, at known receive times.
void writeOneOfEach(const std::string& path, BagCompression c) {
  LogWriter w(path, c);
  w.write("/tf_static", at(0), makeTfs(at(0)));
  w.write("/points", at(0.11), makeScan(4, 8, at(0.0)), CloudFieldLayout::Ouster);
  w.write("/imu", at(0.01), makeImu(at(0.005), false));
  w.write("/scan", at(0.05), makeLaser(at(0.04)));
  w.write("/odom", at(0.02), makeOdom(at(0.015)));
  w.write("/joint_states", at(0.03), makeJoints(at(0.025)));
  w.write("/vehicle_mode", at(0.04), core::ModeSample{at(0.04), "loading"});
  w.close();
}

}  // namespace

class BagCompressionRoundTrip : public ::testing::TestWithParam<BagCompression> {};

TEST_P(BagCompressionRoundTrip, EveryMessageTypeComesBackEqual) {
  test::TempDir dir;
  const std::string path = dir.file("all.bag");
  writeOneOfEach(path, GetParam());
  const LogReader reader(path);
  EXPECT_EQ(reader.compression(), toString(GetParam()));
  EXPECT_EQ(reader.messageCount(), 7u);

  const auto imu = first<core::ImuSample>(reader, "/imu");
  EXPECT_EQ(imu.stamp, at(0.005));
  EXPECT_EQ(imu.frame_id, "imu_link");
  EXPECT_FALSE(imu.has_orientation);
  EXPECT_EQ(imu.angular_velocity, makeImu(at(0), false).angular_velocity);
  EXPECT_EQ(imu.linear_acceleration, makeImu(at(0), false).linear_acceleration);

  const auto laser = first<core::LaserScan2D>(reader, "/scan");
  const auto want = makeLaser(at(0.04));
  EXPECT_EQ(laser.stamp, want.stamp);
  EXPECT_EQ(laser.frame_id, want.frame_id);
  EXPECT_EQ(laser.angle_min, want.angle_min);
  EXPECT_EQ(laser.angle_max, want.angle_max);
  EXPECT_EQ(laser.angle_increment, want.angle_increment);
  EXPECT_EQ(laser.time_increment, want.time_increment);
  EXPECT_EQ(laser.scan_time, want.scan_time);
  EXPECT_EQ(laser.range_min, want.range_min);
  EXPECT_EQ(laser.range_max, want.range_max);
  ASSERT_EQ(laser.ranges.size(), 761u);
  EXPECT_TRUE(std::isnan(laser.ranges[3]));  // kept as sent
  EXPECT_TRUE(std::isinf(laser.ranges[4]));
  for (std::size_t i = 5; i < 761; ++i) ASSERT_EQ(laser.ranges[i], want.ranges[i]) << i;
  EXPECT_EQ(laser.intensities, want.intensities);

  const auto odom = first<core::OdometrySample>(reader, "/odom");
  const auto want_odom = makeOdom(at(0.015));
  EXPECT_EQ(odom.stamp, want_odom.stamp);
  EXPECT_EQ(odom.frame_id, "odom");
  EXPECT_EQ(odom.child_frame_id, "base_link");
  expectPoseNear(odom.pose, want_odom.pose);
  EXPECT_EQ(odom.twist, want_odom.twist);
  EXPECT_EQ(odom.pose_covariance, want_odom.pose_covariance);
  EXPECT_EQ(odom.twist_covariance, want_odom.twist_covariance);

  const auto tfs = first<std::vector<core::TransformStamped>>(reader, "/tf_static");
  const auto want_tfs = makeTfs(at(0));
  ASSERT_EQ(tfs.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(tfs[i].stamp, want_tfs[i].stamp);
    EXPECT_EQ(tfs[i].parent_frame, want_tfs[i].parent_frame);
    EXPECT_EQ(tfs[i].child_frame, want_tfs[i].child_frame);
    expectPoseNear(tfs[i].transform, want_tfs[i].transform);
  }

  const auto joints = first<core::JointStateSample>(reader, "/joint_states");
  EXPECT_EQ(joints.stamp, at(0.025));
  EXPECT_EQ(joints.names, makeJoints(at(0)).names);
  EXPECT_EQ(joints.positions, makeJoints(at(0)).positions);
  EXPECT_EQ(joints.velocities, makeJoints(at(0)).velocities);
  EXPECT_TRUE(joints.efforts.empty());

  const auto mode = first<core::ModeSample>(reader, "/vehicle_mode");
  EXPECT_EQ(mode.mode, "loading");
  EXPECT_EQ(mode.stamp, at(0.04));  // String has no header: the receive time

  const auto scan = first<core::LidarScan>(reader, "/points");
  EXPECT_EQ(scan.points.size(), 32u);
  EXPECT_EQ(scan.stamp, at(0.0));
}

INSTANTIATE_TEST_SUITE_P(AllCompressions, BagCompressionRoundTrip,
                         ::testing::Values(BagCompression::None, BagCompression::LZ4, BagCompression::BZ2),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST(BagRoundTrip, ImuOrientationComesBackWhenPresent) {
  test::TempDir dir;
  {
    LogWriter w(dir.file("imu.bag"));
    w.write("/imu", at(0.01), makeImu(at(0.005), true));
    w.close();
  }
  const auto imu = first<core::ImuSample>(LogReader(dir.file("imu.bag")), "/imu");
  EXPECT_TRUE(imu.has_orientation);
  EXPECT_TRUE(imu.orientation.isApprox(makeImu(at(0), true).orientation, 1e-15));
}

std::string layoutName(const ::testing::TestParamInfo<CloudFieldLayout>& info) {
  const char* names[] = {"Ouster", "Velodyne", "TimestampF64"};
  return names[static_cast<int>(info.param)];
}

class CloudLayoutRoundTrip : public ::testing::TestWithParam<CloudFieldLayout> {};

TEST_P(CloudLayoutRoundTrip, PointsRingsIntensitiesAndTimesComeBack) {
  test::TempDir dir;
  const std::string path = dir.file("cloud.bag");
  const core::LidarScan organised = makeScan(4, 16, at(0.0));
  core::LidarScan loose = makeScan(3, 5, at(0.1));
  loose.points.pop_back();  // 14 points: no longer 3 x 5, so written as one row
  {
    LogWriter w(path);
    w.write("/points", at(0.1), organised, GetParam());
    w.write("/points", at(0.2), loose, GetParam());
    w.close();
  }
  const core::LidarLayout expected_layout[] = {core::LidarLayout::Ouster, core::LidarLayout::Velodyne,
                                               core::LidarLayout::TimestampF64};
  const LogReader reader(path);
  LogStream s = reader.stream({"/points"});
  for (const core::LidarScan* want : {&organised, static_cast<const core::LidarScan*>(&loose)}) {
    auto r = s.next();
    ASSERT_TRUE(r);
    const auto& got = std::get<core::LidarScan>(r->message);
    EXPECT_EQ(got.layout, expected_layout[static_cast<int>(GetParam())]);
    EXPECT_EQ(got.frame_id, "os_sensor");
    EXPECT_EQ(got.dropped_non_finite, 0u);
    // Stamps: exact for integer-ns layouts, within float64-seconds precision for "timestamp".
    EXPECT_NEAR(static_cast<double>((got.stamp - want->stamp).ns), 0.0,
                GetParam() == CloudFieldLayout::TimestampF64 ? 1000.0 : 0.0);
    ASSERT_EQ(got.points.size(), want->points.size());
    for (std::size_t i = 0; i < got.points.size(); ++i) {
      const auto &a = got.points[i], &b = want->points[i];
      ASSERT_EQ(a.position, b.position) << i;
      ASSERT_EQ(a.intensity, b.intensity) << i;
      ASSERT_EQ(a.ring, b.ring) << i;
      ASSERT_NEAR(a.time_offset, b.time_offset, 1e-6) << i;
    }
  }
  EXPECT_FALSE(s.next());
}

TEST_P(CloudLayoutRoundTrip, OrganisedShapeIsKeptOnlyWhenItMatchesThePoints) {
  test::TempDir dir;
  const std::string path = dir.file("cloud.bag");
  core::LidarScan loose = makeScan(3, 5, at(0.1));
  loose.points.pop_back();
  {
    LogWriter w(path);
    w.write("/points", at(0.1), makeScan(4, 16, at(0.0)), GetParam());
    w.write("/points", at(0.2), loose, GetParam());
    w.close();
  }
  LogStream s = LogReader(path).stream({"/points"});
  const auto a = std::get<core::LidarScan>(s.next()->message);
  EXPECT_EQ(a.height, 4u);
  EXPECT_EQ(a.width, 16u);
  const auto b = std::get<core::LidarScan>(s.next()->message);
  EXPECT_EQ(b.height, 1u);
  EXPECT_EQ(b.width, 14u);
}

INSTANTIATE_TEST_SUITE_P(AllLayouts, CloudLayoutRoundTrip,
                         ::testing::Values(CloudFieldLayout::Ouster, CloudFieldLayout::Velodyne,
                                           CloudFieldLayout::TimestampF64),
                         layoutName);

TEST(BagRoundTrip, StreamInterleavesTopicsByReceiveTime) {
  test::TempDir dir;
  const std::string path = dir.file("order.bag");
  {
    LogWriter w(path);
    // Written topic by topic, not in time order.
    for (int i = 0; i < 10; ++i) w.write("/imu", at(0.01 * i + 0.001), makeImu(at(0.01 * i), false));
    for (int i = 0; i < 4; ++i) w.write("/odom", at(0.025 * i + 0.002), makeOdom(at(0.025 * i)));
    w.write("/vehicle_mode", at(0.05), core::ModeSample{at(0.05), "navigating"});
    w.close();
  }
  const LogReader reader(path);
  LogStream s = reader.stream({"/imu", "/odom", "/vehicle_mode"});
  EXPECT_EQ(s.total(), 15u);
  std::vector<std::string> topics;
  std::map<std::string, std::size_t> seen;
  Stamp last{};
  while (auto r = s.next()) {
    EXPECT_GE(r->receive_time, last);
    last = r->receive_time;
    EXPECT_EQ(r->index, seen[r->topic]++);
    topics.push_back(r->topic);
  }
  EXPECT_EQ(topics.size(), 15u);
  EXPECT_EQ(topics[0], "/imu");   // 0.001
  EXPECT_EQ(topics[1], "/odom");  // 0.002
  EXPECT_EQ(topics[2], "/imu");   // 0.011
  EXPECT_EQ(topics[3], "/imu");   // 0.021
  EXPECT_EQ(topics[4], "/odom");  // 0.027
  EXPECT_EQ(seen["/imu"], 10u);
  EXPECT_EQ(seen["/odom"], 4u);
  EXPECT_EQ(seen["/vehicle_mode"], 1u);
}

TEST(BagRoundTrip, TimeWindowStreamKeepsIndicesFromTheStartOfTheBag) {
  test::TempDir dir;
  const std::string path = dir.file("window.bag");
  {
    LogWriter w(path);
    for (int i = 0; i < 10; ++i) w.write("/imu", at(0.01 * i), makeImu(at(0.01 * i), false));
    w.close();
  }
  LogStream s = LogReader(path).stream({"/imu"}, at(0.03), at(0.06));
  EXPECT_EQ(s.total(), 4u);
  std::vector<std::size_t> indices;
  while (auto r = s.next()) indices.push_back(r->index);
  EXPECT_EQ(indices, (std::vector<std::size_t>{3, 4, 5, 6}));
}

TEST(BagRoundTrip, TopicInfoGivesCountsRatesFramesAndDetails) {
  test::TempDir dir;
  const std::string path = dir.file("info.bag");
  {
    LogWriter w(path);
    for (int i = 0; i < 21; ++i) w.write("/imu", at(0.005 * i), makeImu(at(0.005 * i), false));
    for (int i = 0; i < 3; ++i)
      w.write("/points", at(0.1 * i), makeScan(2, 100, at(0.1 * i)), CloudFieldLayout::Ouster);
    w.write("/scan", at(0.05), makeLaser(at(0.04)));
    w.write("/odom", at(0.02), makeOdom(at(0.015)));
    w.write("/tf_static", at(0), makeTfs(at(0)));
    w.write("/joint_states", at(0.03), makeJoints(at(0.025)));
    const char* modes[] = {"navigating", "navigating", "loading", "navigating", "dumping"};
    for (int i = 0; i < 5; ++i) w.write("/vehicle_mode", at(0.01 * i), core::ModeSample{at(0.01 * i), modes[i]});
    w.close();
  }
  const LogReader reader(path);
  ASSERT_EQ(reader.topics().size(), 7u);
  std::vector<std::string> names;
  for (const auto& t : reader.topics()) names.push_back(t.name);
  EXPECT_EQ(names, (std::vector<std::string>{"/imu", "/joint_states", "/odom", "/points", "/scan", "/tf_static",
                                             "/vehicle_mode"}));
  EXPECT_EQ(reader.startTime(), at(0));
  EXPECT_EQ(reader.endTime(), at(0.2));
  EXPECT_EQ(reader.messageCount(), 21u + 3 + 1 + 1 + 1 + 1 + 5);
  EXPECT_GT(reader.fileSize(), 0u);
  EXPECT_EQ(reader.fileSize(), std::filesystem::file_size(path));
  EXPECT_EQ(reader.compression(), "lz4");

  const TopicInfo* imu = reader.topic("/imu");
  ASSERT_TRUE(imu);
  EXPECT_EQ(imu->type, "sensor_msgs/Imu");
  EXPECT_EQ(imu->kind, MessageKind::Imu);
  EXPECT_EQ(imu->count, 21u);
  EXPECT_EQ(imu->first, at(0));
  EXPECT_EQ(imu->last, at(0.1));
  EXPECT_NEAR(imu->rate_hz, 200.0, 1e-6);
  EXPECT_EQ(imu->frame_id, "imu_link");
  EXPECT_EQ(imu->details, "IMU, orientation: no");

  const TopicInfo* points = reader.topic("/points");
  EXPECT_EQ(points->kind, MessageKind::PointCloud2);
  EXPECT_NEAR(points->rate_hz, 10.0, 1e-6);
  EXPECT_EQ(points->frame_id, "os_sensor");
  EXPECT_EQ(points->details, "3D LiDAR 2 x 100, ouster (t uint32 ns, ring), 0.0099 s sweep");

  EXPECT_EQ(reader.topic("/scan")->details, "2D LiDAR 761 beams, 190.0 deg, 0.25 deg step, range 0.5-80 m");
  EXPECT_EQ(reader.topic("/scan")->rate_hz, 0.0);  // one message
  EXPECT_EQ(reader.topic("/scan")->frame_id, "laser_front");
  EXPECT_EQ(reader.topic("/odom")->details, "odometry odom -> base_link");
  EXPECT_EQ(reader.topic("/odom")->frame_id, "odom");
  EXPECT_EQ(reader.topic("/tf_static")->details, "static transforms: 2 (base_link->laser_front, base_link->os_sensor)");
  EXPECT_EQ(reader.topic("/tf_static")->frame_id, "");
  EXPECT_EQ(reader.topic("/joint_states")->details, "joint state: articulation, boom");
  EXPECT_EQ(reader.topic("/vehicle_mode")->details, "vehicle mode: navigating, loading, dumping");
  EXPECT_EQ(reader.topic("/vehicle_mode")->kind, MessageKind::String);
  EXPECT_EQ(reader.topic("/nope"), nullptr);

  EXPECT_EQ(reader.topicsOfKind(MessageKind::Imu), (std::vector<std::string>{"/imu"}));
  EXPECT_TRUE(reader.topicsOfKind(MessageKind::Other).empty());

  const core::TransformTree tree = reader.staticTransforms();
  EXPECT_EQ(tree.size(), 2u);
  expectPoseNear(tree.lookup("base_link", "os_sensor"), makeTfs(at(0))[0].transform);
}

TEST(BagRoundTrip, StreamOutlivesItsReader) {
  test::TempDir dir;
  writeOneOfEach(dir.file("a.bag"), BagCompression::LZ4);
  std::optional<LogStream> s;
  {
    const LogReader reader(dir.file("a.bag"));
    s.emplace(reader.stream({"/imu", "/odom"}));
  }
  std::size_t n = 0;
  while (s->next()) ++n;
  EXPECT_EQ(n, 2u);
}

TEST(BagRoundTrip, MessageKindNamesAndRosTypes) {
  EXPECT_EQ(kindOfType("sensor_msgs/PointCloud2"), MessageKind::PointCloud2);
  EXPECT_EQ(kindOfType("tf2_msgs/TFMessage"), MessageKind::Tf);
  EXPECT_EQ(kindOfType("tf/tfMessage"), MessageKind::Tf);
  EXPECT_EQ(kindOfType("nav_msgs/Odometry"), MessageKind::Odometry);
  EXPECT_EQ(kindOfType("geometry_msgs/PoseStamped"), MessageKind::Other);
  EXPECT_STREQ(toString(MessageKind::PointCloud2), "pointcloud2");
  EXPECT_STREQ(toString(MessageKind::LaserScan), "laserscan");
  EXPECT_STREQ(toString(MessageKind::Other), "other");
}

TEST(LogWriter, FileAppearsOnlyOnClose) {
  test::TempDir dir;
  const std::string path = dir.file("atomic.bag");
  LogWriter w(path);
  w.write("/imu", at(0), makeImu(at(0), false));
  EXPECT_FALSE(std::filesystem::exists(path));
  w.close();
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);  // no temp file left
  EXPECT_THROW(w.write("/imu", at(1), makeImu(at(1), false)), core::Error);
}

TEST(LogWriter, DestroyedWithoutCloseLeavesNoFileAndKeepsTheOldOne) {
  test::TempDir dir;
  const std::string path = dir.file("keep.bag");
  writeOneOfEach(path, BagCompression::None);
  const auto size = std::filesystem::file_size(path);
  {
    LogWriter w(path);
    w.write("/imu", at(0), makeImu(at(0), false));
  }
  EXPECT_EQ(std::filesystem::file_size(path), size);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

TEST(LogWriter, BadPathsAndTimesAreErrors) {
  test::TempDir dir;
  EXPECT_THROW(LogWriter(dir.file("missing/x.bag")), core::Error);
  LogWriter w(dir.file("t.bag"));
  try {
    w.write("/imu", Stamp{0}, makeImu(at(0), false));
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.record(), "topic /imu at 0.000000000");
    EXPECT_EQ(e.reason(), "a bag's receive times must be after 1970-01-01");
  }
  EXPECT_THROW(w.write("/imu", at(0), makeImu(Stamp{-5}, false)), core::Error);
}

TEST(LogWriter, OusterTimeOffsetThatDoesNotFitIsAnError) {
  test::TempDir dir;
  LogWriter w(dir.file("t.bag"));
  core::LidarScan scan = makeScan(1, 2, at(0));
  scan.points[1].time_offset = 5.f;  // > 4.29 s of uint32 nanoseconds
  try {
    w.write("/points", at(0.1), scan, CloudFieldLayout::Ouster);
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.reason(), "point time offset 5.000000 s does not fit Ouster's t field (uint32 ns)");
  }
  EXPECT_NO_THROW(w.write("/points", at(0.1), scan, CloudFieldLayout::Velodyne));
}

// Studio jobs read and write bags on several threads at once. rosbag's plugin loading is
// not thread-safe (engine/io/bag_handle.hpp): without the engine's lock this crashed in
// class_loader. Also run under ThreadSanitizer through tests/concurrency's studio jobs.
TEST(BagRoundTrip, BagsWrittenAndReadOnSeveralThreadsAtOnceComeBackWhole) {
  test::TempDir dir;
  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 25; ++i) {
        const std::string path = dir.file("t" + std::to_string(t) + "_" + std::to_string(i) + ".bag");
        {
          LogWriter w(path);
          for (int k = 0; k < 5; ++k) w.write("/odom", at(k), makeOdom(at(k)));
          w.close();
        }
        LogReader r(path);
        std::size_t n = 0;
        LogStream s = r.stream({"/odom"});
        while (s.next()) ++n;
        if (n != 5) ++wrong;
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(wrong.load(), 0);
}
