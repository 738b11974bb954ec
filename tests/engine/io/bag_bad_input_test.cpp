// Bad input never crashes and never silently passes: each case checks the message text.
#include <geometry_msgs/PoseStamped.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "engine/core/error.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/bag_writer.hpp"
#include "tests/support/sample_bag.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using namespace adit::io;
using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace {

/// Writes one hand-made message with the raw rosbag API (receive time 100 s).
template <class M>
std::string rawBag(const test::TempDir& dir, const std::string& topic, const M& msg) {
  const std::string path = dir.file("raw.bag");
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  bag.write(topic, ros::Time(100, 0), msg);
  bag.close();
  return path;
}

std::string openError(const std::string& path) {
  try {
    LogReader r(path);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "no error";
}

/// Opens the bag and streams every topic to the end; the error text, or "no error".
std::string readAllError(const std::string& path) {
  try {
    const LogReader r(path);
    std::vector<std::string> topics;
    for (const auto& t : r.topics()) {
      if (t.kind != MessageKind::Other) topics.push_back(t.name);
    }
    LogStream s = r.stream(topics);
    while (s.next()) {
    }
  } catch (const core::Error& e) {
    return e.what();
  }
  return "no error";
}

std::string streamError(const std::string& path, const std::string& topic) {
  try {
    LogStream s = LogReader(path).stream({topic});
    while (s.next()) {
    }
  } catch (const core::Error& e) {
    return e.what();
  }
  return "no error";
}

sensor_msgs::PointCloud2 xyzCloud(const std::vector<Eigen::Vector3f>& points) {
  sensor_msgs::PointCloud2 c;
  c.header.stamp = ros::Time(99, 500000000);
  c.header.frame_id = "velodyne";
  const char* names[] = {"x", "y", "z"};
  for (std::uint32_t i = 0; i < 3; ++i) {
    sensor_msgs::PointField f;
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    c.fields.push_back(f);
  }
  c.height = 1;
  c.width = static_cast<std::uint32_t>(points.size());
  c.point_step = 12;
  c.row_step = 12 * c.width;
  c.data.resize(c.row_step);
  std::memcpy(c.data.data(), points.data(), c.data.size());
  return c;
}

sensor_msgs::LaserScan laser(std::size_t ranges, std::size_t intensities) {
  sensor_msgs::LaserScan s;
  s.angle_min = static_cast<float>(-95 * 3.14159265358979323846 / 180);
  s.angle_max = static_cast<float>(95 * 3.14159265358979323846 / 180);
  s.angle_increment = static_cast<float>(0.25 * 3.14159265358979323846 / 180);  // 761 beams
  s.range_max = 80;
  s.ranges.assign(ranges, 5.f);
  s.intensities.assign(intensities, 1.f);
  return s;
}

void truncate(const std::string& path, std::uintmax_t size) { std::filesystem::resize_file(path, size); }

}  // namespace

TEST(BagBadInput, MissingFileSaysNoSuchFile) {
  test::TempDir dir;
  EXPECT_EQ(openError(dir.file("nope.bag")), dir.file("nope.bag") + ": no such file");
}

TEST(BagBadInput, TextFileIsNotABag) {
  test::TempDir dir;
  test::writeText(dir.file("notes.bag"), "hello, this is not a bag\n");
  EXPECT_EQ(openError(dir.file("notes.bag")),
            dir.file("notes.bag") + ": not a ROS1 bag (it starts with 'hello, this i', not '#ROSBAG V2.0')");
  test::writeText(dir.file("empty.bag"), "");
  EXPECT_EQ(openError(dir.file("empty.bag")), dir.file("empty.bag") + ": not a ROS1 bag (the file is empty)");
  EXPECT_EQ(openError(dir.path()), dir.path() + ": not a ROS1 bag (it is a folder)");
}

TEST(BagBadInput, TruncatedBagIsAnErrorAtEverySize) {
  test::TempDir dir;
  const std::string good = dir.file("good.bag");
  test::writeSampleBag(good);
  const auto size = std::filesystem::file_size(good);
  const std::string cut = dir.file("cut.bag");
  // 60 % as the brief asks, then sizes that end inside the magic line, the file header,
  // the first chunk, and the index at the end.
  for (std::uintmax_t n : {size * 6 / 10, std::uintmax_t{5}, std::uintmax_t{13}, std::uintmax_t{100},
                           std::uintmax_t{4200}, size / 3, size * 9 / 10, size - 100, size - 1}) {
    std::filesystem::copy_file(good, cut, std::filesystem::copy_options::overwrite_existing);
    truncate(cut, n);
    const std::string e = readAllError(cut);
    EXPECT_THAT(e, StartsWith(cut + ": truncated or corrupt bag (")) << "size " << n;
  }
  std::filesystem::copy_file(good, cut, std::filesystem::copy_options::overwrite_existing);
  truncate(cut, size * 6 / 10);
  EXPECT_THAT(openError(cut), HasSubstr("but the file has " + std::to_string(size * 6 / 10) + " bytes"));
}

TEST(BagBadInput, RecordingThatWasNeverClosedHasNoIndex) {
  test::TempDir dir;
  const std::string path = dir.file("open.bag");
  test::writeSampleBag(path, BagCompression::None);
  // A bag whose writer died keeps index_pos = 0 in its file header.
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  std::string head(4096, '\0');
  f.read(head.data(), static_cast<std::streamsize>(head.size()));
  const auto at = head.find("index_pos=");
  ASSERT_NE(at, std::string::npos);
  f.seekp(static_cast<std::streamoff>(at + 10));
  const char zeros[8] = {};
  f.write(zeros, 8);
  f.close();
  EXPECT_EQ(openError(path),
            path +
                ": truncated or corrupt bag (it has no index: the recording was not closed; `rosbag reindex` may "
                "recover it)");
}

TEST(BagBadInput, CorruptChunkNamesTheRecord) {
  test::TempDir dir;
  const std::string path = dir.file("corrupt.bag");
  test::writeSampleBag(path, BagCompression::LZ4);
  // Overwrite compressed bytes in the middle of the first chunk.
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(4096 + 20000);
    const std::string junk(3000, '\x5a');
    f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  const std::string e = readAllError(path);
  EXPECT_THAT(e, StartsWith(path + ": "));
  EXPECT_THAT(e, HasSubstr(": message "));  // names the record whose chunk failed
  EXPECT_THAT(e, HasSubstr("truncated or corrupt bag (ROSLZ4_"));
}

TEST(BagBadInput, UnknownMessageTypeOnARequestedTopic) {
  test::TempDir dir;
  geometry_msgs::PoseStamped pose;
  pose.pose.orientation.w = 1;
  const std::string path = rawBag(dir, "/pose", pose);
  const LogReader reader(path);
  ASSERT_TRUE(reader.topic("/pose"));
  EXPECT_EQ(reader.topic("/pose")->kind, MessageKind::Other);
  EXPECT_EQ(reader.topic("/pose")->details, "");
  EXPECT_EQ(streamError(path, "/pose"),
            path + ": topic /pose: type geometry_msgs/PoseStamped is not one Adit can decode");
}

TEST(BagBadInput, AbsentTopicListsTheTopicsThatAreThere) {
  test::TempDir dir;
  test::writeSampleBag(dir.file("s.bag"));
  EXPECT_EQ(streamError(dir.file("s.bag"), "/velodyne_points"),
            dir.file("s.bag") +
                ": topic /velodyne_points: not in the bag (topics: /imu, /joint_states, /odom, /os_cloud_node/points, "
                "/scan_front, /scan_rear, /tf_static, /vehicle_mode)");
}

TEST(BagBadInput, CloudWithoutXNamesTheMessageAndItsFields) {
  test::TempDir dir;
  sensor_msgs::PointCloud2 c = xyzCloud({{1, 2, 3}});
  c.fields[0].name = "intensity";
  const std::string path = rawBag(dir, "/points", c);
  const std::string reason = "PointCloud2 has no 'x' field (fields: intensity y z)";
  EXPECT_EQ(streamError(path, "/points"), path + ": message 0 on /points (sensor_msgs/PointCloud2): " + reason);
  // The summary still opens and says what is wrong.
  EXPECT_EQ(LogReader(path).topic("/points")->details,
            "cannot decode message 0 on /points (sensor_msgs/PointCloud2): " + reason);
}

TEST(BagBadInput, CloudWithShortDataSaysHowManyBytes) {
  test::TempDir dir;
  sensor_msgs::PointCloud2 c = xyzCloud({{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
  c.data.resize(30);
  EXPECT_EQ(streamError(rawBag(dir, "/points", c), "/points"),
            dir.file("raw.bag") +
                ": message 0 on /points (sensor_msgs/PointCloud2): PointCloud2 data holds 30 bytes, header says 36 "
                "(row_step 36 x height 1)");
}

TEST(BagBadInput, BigEndianCloudIsRejected) {
  test::TempDir dir;
  sensor_msgs::PointCloud2 c = xyzCloud({{1, 2, 3}});
  c.is_bigendian = true;
  EXPECT_THAT(streamError(rawBag(dir, "/points", c), "/points"),
              HasSubstr("PointCloud2 is big-endian (is_bigendian = true), which Adit does not read"));
}

TEST(BagBadInput, FieldOutsideThePointIsRejected) {
  test::TempDir dir;
  sensor_msgs::PointCloud2 c = xyzCloud({{1, 2, 3}});
  c.fields[2].offset = 10;
  EXPECT_THAT(streamError(rawBag(dir, "/points", c), "/points"),
              HasSubstr("PointCloud2 field 'z' (offset 10, 4 bytes) lies outside point_step 12"));
  c.fields[2].offset = 8;
  c.fields[2].datatype = 9;
  EXPECT_THAT(streamError(rawBag(dir, "/points", c), "/points"), HasSubstr("field 'z' has unknown datatype 9"));
}

TEST(BagBadInput, NonFiniteAndNoReturnPointsAreDroppedAndCounted) {
  test::TempDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const std::string path =
      rawBag(dir, "/points", xyzCloud({{1, 2, 3}, {nan, 0, 0}, {0, inf, 0}, {0, 0, -inf}, {0, 0, 0}, {4, 5, 6}}));
  LogStream s = LogReader(path).stream({"/points"});
  const auto scan = std::get<core::LidarScan>(s.next()->message);
  ASSERT_EQ(scan.points.size(), 2u);
  EXPECT_EQ(scan.dropped_non_finite, 4u);
  EXPECT_EQ(scan.points[0].position, Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(scan.points[1].position, Eigen::Vector3f(4, 5, 6));
  EXPECT_EQ(scan.layout, core::LidarLayout::Unknown);
  EXPECT_EQ(scan.stamp, core::Stamp::fromSecNsec(99, 500000000));
}

TEST(BagBadInput, LaserScanRangesMustMatchItsAngles) {
  test::TempDir dir;
  EXPECT_EQ(streamError(rawBag(dir, "/scan", laser(771, 0)), "/scan"),
            dir.file("raw.bag") +
                ": message 0 on /scan (sensor_msgs/LaserScan): LaserScan has 771 ranges but its "
                "angles give 761");
  EXPECT_EQ(streamError(rawBag(dir, "/scan", laser(761, 760)), "/scan"),
            dir.file("raw.bag") +
                ": message 0 on /scan (sensor_msgs/LaserScan): LaserScan has 760 intensities for 761 ranges");
}

TEST(BagBadInput, LaserScanOneBeamOffIsAcceptedAsDriversRound) {
  test::TempDir dir;
  for (std::size_t n : {760u, 761u, 762u}) {
    EXPECT_EQ(streamError(rawBag(dir, "/scan", laser(n, n)), "/scan"), "no error") << n;
  }
  EXPECT_NE(streamError(rawBag(dir, "/scan", laser(759, 0)), "/scan"), "no error");
}

TEST(BagBadInput, JointStateWithMismatchedArraysIsRejected) {
  test::TempDir dir;
  sensor_msgs::JointState js;
  js.name = {"articulation", "boom"};
  js.position = {0.1};
  EXPECT_THAT(streamError(rawBag(dir, "/joint_states", js), "/joint_states"),
              HasSubstr("JointState has 1 positions for 2 names"));
}
