// An independent check of what LogWriter writes: Debian's python rosbag module (which
// deserialises with classes generated from the definitions stored in the bag) and the
// `rosbag info` tool read our bags and see the same topics, types, counts and values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "engine/io/bag_writer.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using namespace adit::io;
using ::testing::ContainsRegex;

namespace {

constexpr const char* kPython = "/usr/bin/python3";
constexpr const char* kRosbag = "/usr/bin/rosbag";
const core::Stamp kT0 = core::Stamp::fromSecNsec(1700000000, 250000000);
core::Stamp at(double s) { return kT0 + core::Duration::fromSeconds(s); }

/// Runs a shell command; returns its exit status and stdout + stderr.
int run(const std::string& command, std::string* output) {
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), pipe)) > 0) output->append(buf, n);
  return ::pclose(pipe);
}

/// Prints "key=value" lines for a few fields of the first message on each topic.
constexpr const char* kReader = R"PY(
import struct, sys, rosbag
bag = rosbag.Bag(sys.argv[1])
info = bag.get_type_and_topic_info()
for topic, t in sorted(info.topics.items()):
    print("topic %s=%s %d" % (topic, t.msg_type, t.message_count))
seen = set()
for topic, msg, t in bag.read_messages():
    if topic in seen:
        continue
    seen.add(topic)
    print("%s.receive=%d.%09d" % (topic, t.secs, t.nsecs))
    if topic == "/points":
        print("/points.shape=%d %d %d %d" % (msg.height, msg.width, msg.point_step, msg.row_step))
        print("/points.fields=%s" % " ".join("%s:%d:%d" % (f.name, f.offset, f.datatype) for f in msg.fields))
        x, y, z = struct.unpack_from("<fff", msg.data, msg.point_step)
        (tns,) = struct.unpack_from("<I", msg.data, msg.point_step + 20)
        (ring,) = struct.unpack_from("<H", msg.data, msg.point_step + 26)
        print("/points.p1=%r %r %r %d %d" % (x, y, z, tns, ring))
        print("/points.stamp=%d.%09d %s" % (msg.header.stamp.secs, msg.header.stamp.nsecs, msg.header.frame_id))
    elif topic == "/imu":
        print("/imu.values=%r %r %s" % (msg.angular_velocity.z, msg.orientation_covariance[0], msg.header.frame_id))
    elif topic == "/scan":
        print("/scan.values=%d %r %r" % (len(msg.ranges), msg.angle_min, msg.ranges[10]))
    elif topic == "/odom":
        print("/odom.values=%r %s %s %r" % (msg.pose.pose.position.x, msg.header.frame_id, msg.child_frame_id,
                                           msg.pose.covariance[1]))
    elif topic == "/tf_static":
        tf = msg.transforms[0]
        print("/tf_static.values=%s %s %r" % (tf.header.frame_id, tf.child_frame_id, tf.transform.translation.z))
    elif topic == "/joint_states":
        print("/joint_states.values=%s %r" % (msg.name[0], msg.position[0]))
    elif topic == "/vehicle_mode":
        print("/vehicle_mode.values=%s" % msg.data)
)PY";

std::map<std::string, std::string> parseLines(const std::string& out) {
  std::map<std::string, std::string> kv;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) kv[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return kv;
}

std::string writeBag(const test::TempDir& dir, BagCompression c) {
  const std::string path = dir.file("ours.bag");
  LogWriter w(path, c);
  core::LidarScan scan;
  scan.stamp = at(0);
  scan.frame_id = "os_sensor";
  scan.height = 2;
  scan.width = 2;
  for (int i = 0; i < 4; ++i) {
    core::LidarPoint p;
    p.position = Eigen::Vector3f(1.5f * i, -0.25f, 2.0f);
    p.ring = static_cast<std::uint16_t>(i / 2);
    p.time_offset = 0.0125f * (i % 2);
    scan.points.push_back(p);
  }
  w.write("/points", at(0.1), scan, CloudFieldLayout::Ouster);
  w.write("/points", at(0.2), scan, CloudFieldLayout::Ouster);
  core::ImuSample imu;
  imu.stamp = at(0);
  imu.frame_id = "imu_link";
  imu.angular_velocity.z() = 0.375;
  for (int i = 0; i < 3; ++i) w.write("/imu", at(0.005 * i), imu);
  core::LaserScan2D laser;
  laser.stamp = at(0);
  laser.angle_min = -1.5f;
  laser.angle_max = 1.5f;
  laser.angle_increment = 0.25f;
  for (int i = 0; i < 13; ++i) laser.ranges.push_back(0.5f * i);
  w.write("/scan", at(0.05), laser);
  core::OdometrySample odom;
  odom.stamp = at(0);
  odom.frame_id = "odom";
  odom.child_frame_id = "base_link";
  odom.pose.translation().x() = 12.75;
  odom.pose_covariance(0, 1) = 3.5;
  w.write("/odom", at(0.02), odom);
  w.write(
      "/tf_static", at(0),
      std::vector<core::TransformStamped>{{at(0), "base_link", "os_sensor", core::makePose3(0.5, 0, 2.25, 0, 0, 0)}});
  w.write("/joint_states", at(0.03), core::JointStateSample{at(0.03), {"articulation"}, {-0.125}, {}, {}});
  w.write("/vehicle_mode", at(0.04), core::ModeSample{at(0.04), "loading"});
  w.close();
  return path;
}

}  // namespace

TEST(BagIndependentReader, PythonRosbagReadsOurTopicsAndValues) {
  if (!std::filesystem::exists(kPython)) GTEST_SKIP() << kPython << " is absent";
  std::string probe;
  if (run(std::string(kPython) + " -c 'import rosbag'", &probe) != 0) {
    GTEST_SKIP() << "Debian's python3-rosbag is not installed: " << probe;
  }
  test::TempDir dir;
  const std::string bag = writeBag(dir, BagCompression::LZ4);
  const std::string script = dir.file("read.py");
  test::writeText(script, kReader);
  std::string out;
  ASSERT_EQ(run(std::string(kPython) + " " + script + " " + bag, &out), 0) << out;
  auto kv = parseLines(out);
  EXPECT_EQ(kv["topic /points"], "sensor_msgs/PointCloud2 2");
  EXPECT_EQ(kv["topic /imu"], "sensor_msgs/Imu 3");
  EXPECT_EQ(kv["topic /scan"], "sensor_msgs/LaserScan 1");
  EXPECT_EQ(kv["topic /odom"], "nav_msgs/Odometry 1");
  EXPECT_EQ(kv["topic /tf_static"], "tf2_msgs/TFMessage 1");
  EXPECT_EQ(kv["topic /joint_states"], "sensor_msgs/JointState 1");
  EXPECT_EQ(kv["topic /vehicle_mode"], "std_msgs/String 1");
  EXPECT_EQ(kv.size(), 7u + 7u + 4u + 6u) << out;  // topics, receive times, per-type values

  EXPECT_EQ(kv["/points.receive"], "1700000000.350000000");
  EXPECT_EQ(kv["/points.shape"], "2 2 48 96");
  EXPECT_EQ(kv["/points.fields"],
            "x:0:7 y:4:7 z:8:7 intensity:16:7 t:20:6 reflectivity:24:4 ring:26:4 ambient:28:4 range:32:6");
  EXPECT_EQ(kv["/points.p1"], "1.5 -0.25 2.0 12500000 0");
  EXPECT_EQ(kv["/points.stamp"], "1700000000.250000000 os_sensor");
  EXPECT_EQ(kv["/imu.values"], "0.375 -1.0 imu_link");  // no orientation: covariance[0] = -1
  EXPECT_EQ(kv["/scan.values"], "13 -1.5 5.0");
  EXPECT_EQ(kv["/odom.values"], "12.75 odom base_link 3.5");
  EXPECT_EQ(kv["/tf_static.values"], "base_link os_sensor 2.25");
  EXPECT_EQ(kv["/joint_states.values"], "articulation -0.125");
  EXPECT_EQ(kv["/vehicle_mode.values"], "loading");
}

TEST(BagIndependentReader, RosbagInfoListsOurTopicsAndCompression) {
  if (!std::filesystem::exists(kRosbag)) GTEST_SKIP() << kRosbag << " is absent (Debian package python3-rosbag)";
  test::TempDir dir;
  for (BagCompression c : {BagCompression::BZ2, BagCompression::None}) {
    const std::string bag = writeBag(dir, c);
    std::string out;
    ASSERT_EQ(run(std::string(kRosbag) + " info " + bag, &out), 0) << out;
    EXPECT_THAT(out, ContainsRegex("messages: +10"));
    EXPECT_THAT(out, ContainsRegex(c == BagCompression::BZ2 ? "compression: +bz2" : "compression: +none"));
    EXPECT_THAT(out, ContainsRegex("/points +2 msgs +: sensor_msgs/PointCloud2"));
    EXPECT_THAT(out, ContainsRegex("/imu +3 msgs +: sensor_msgs/Imu"));
    EXPECT_THAT(out, ContainsRegex("/scan +1 msg +: sensor_msgs/LaserScan"));
    EXPECT_THAT(out, ContainsRegex("/odom +1 msg +: nav_msgs/Odometry"));
    EXPECT_THAT(out, ContainsRegex("/tf_static +1 msg +: tf2_msgs/TFMessage"));
    EXPECT_THAT(out, ContainsRegex("/joint_states +1 msg +: sensor_msgs/JointState"));
    EXPECT_THAT(out, ContainsRegex("/vehicle_mode +1 msg +: std_msgs/String"));
  }
}
