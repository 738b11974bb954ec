// The length check of serialized messages (engine/io/ros_wire.hpp): a damaged length is
// refused, naming the field, before roscpp allocates for it; every valid message passes.
// The first inputs are what the fuzz target adit_fuzz_ros_pointcloud2 found (tests/fuzz).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <ros/serialization.h>
#include <rosbag/bag.h>

#include <cstring>
#include <filesystem>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/ros_decode.hpp"
#include "engine/io/ros_messages.hpp"
#include "engine/io/ros_pointcloud2.hpp"
#include "engine/io/ros_wire.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using io::MessageKind;
using ::testing::HasSubstr;

namespace {

// The WireError (or core::Error) text of decoding the bytes, or "no error".
std::string decodeError(MessageKind kind, const std::vector<std::uint8_t>& bytes) {
  try {
    return test::errorOf([&] { io::detail::decodeSerialized(kind, bytes.data(), bytes.size(), core::Stamp{}); });
  } catch (const io::detail::WireError& e) {
    return e.what();
  }
}

template <class M>
std::vector<std::uint8_t> serialized(const M& msg) {
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(msg));
  ros::serialization::OStream stream(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(stream, msg);
  return bytes;
}

core::LidarScan smallScan() {
  core::LidarScan s;
  s.stamp = core::Stamp::fromSeconds(100);
  s.frame_id = "os_sensor";
  for (int i = 0; i < 4; ++i) {
    core::LidarPoint p;
    p.position = Eigen::Vector3f(1.f + i, 2.f, 0.5f);
    p.time_offset = 1e-3f * i;
    s.points.push_back(p);
  }
  return s;
}

// Every kind of message Adit decodes, serialized as a driver writes it.
std::vector<std::pair<MessageKind, std::vector<std::uint8_t>>> validMessages() {
  core::ImuSample imu;
  imu.frame_id = "imu";
  core::LaserScan2D laser;
  laser.frame_id = "laser";
  laser.angle_min = -0.5f, laser.angle_max = 0.5f, laser.angle_increment = 0.5f, laser.range_max = 80.f;
  laser.ranges = {1.f, 2.f, 3.f};
  laser.intensities = {1.f, 1.f, 1.f};
  core::OdometrySample odom;
  odom.frame_id = "odom", odom.child_frame_id = "base_link";
  core::TransformStamped tf;
  tf.parent_frame = "base_link", tf.child_frame = "laser";
  core::JointStateSample joints;
  joints.names = {"articulation", "boom"};
  joints.positions = {0.1, 0.2};
  joints.velocities = {0.0, 0.0};
  core::ModeSample mode{core::Stamp{}, "loading"};
  return {{MessageKind::PointCloud2, serialized(io::detail::toRos(smallScan(), io::CloudFieldLayout::Ouster))},
          {MessageKind::PointCloud2, serialized(io::detail::toRos(smallScan(), io::CloudFieldLayout::Velodyne))},
          {MessageKind::PointCloud2, serialized(io::detail::toRos(smallScan(), io::CloudFieldLayout::TimestampF64))},
          {MessageKind::Imu, serialized(io::detail::toRos(imu))},
          {MessageKind::LaserScan, serialized(io::detail::toRos(laser))},
          {MessageKind::Odometry, serialized(io::detail::toRos(odom))},
          {MessageKind::Tf, serialized(io::detail::toRos(std::vector<core::TransformStamped>{tf, tf}))},
          {MessageKind::JointState, serialized(io::detail::toRos(joints))},
          {MessageKind::String, serialized(io::detail::toRos(mode))}};
}

}  // namespace

TEST(RosWire, ACloudWhoseFieldCountExceedsItsBytesIsRefusedBeforeAllocating) {
  // 51 bytes: header (frame os_sensor), height 2, width 16, then a field count of 0xf1000000;
  // roscpp resized the field list to 4 billion entries (about 190 GB) before noticing.
  const std::vector<std::uint8_t> bytes = {0x00, 0x00, 0x00, 0x00, 0x00, 0xf1, 0x53, 0x65, 0x00, 0x65, 0xcd, 0x1d, 0x09,
                                           0x00, 0x00, 0x00, 0x6f, 0x73, 0x5f, 0x73, 0x65, 0x6e, 0x73, 0x6f, 0x72, 0x02,
                                           0x00, 0x00, 0x00, 0x10, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xf1, 0x53, 0x65,
                                           0x00, 0x09, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x78, 0x00};
  EXPECT_EQ(decodeError(MessageKind::PointCloud2, bytes),
            "field 'fields' says 4043309056 elements of at least 13 bytes, but 13 bytes remain");
}

TEST(RosWire, ACloudWhoseDataLengthExceedsItsBytesIsRefusedNamingTheField) {
  std::vector<std::uint8_t> bytes = serialized(io::detail::toRos(smallScan(), io::CloudFieldLayout::Velodyne));
  // The data length sits 4 bytes before the data and the final is_dense byte.
  const std::size_t data_bytes = 4 * 22;  // Velodyne layout: point_step 22
  const std::size_t at = bytes.size() - 1 - data_bytes - 4;
  const std::uint32_t huge = 0xfffffff0u;
  std::memcpy(bytes.data() + at, &huge, 4);
  EXPECT_EQ(decodeError(MessageKind::PointCloud2, bytes),
            "field 'data' says 4294967280 elements of 1 byte, but 89 bytes remain");
}

TEST(RosWire, EveryKindOfValidMessagePassesTheCheckAndDecodes) {
  for (const auto& [kind, bytes] : validMessages())
    EXPECT_EQ(decodeError(kind, bytes), "no error") << io::toString(kind);
}

TEST(RosWire, AMessageCutOffAnywhereIsRefusedSayingWhereItEnds) {
  for (const auto& [kind, bytes] : validMessages()) {
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
      const std::string e = decodeError(kind, cut);
      EXPECT_TRUE(e.find("the message ends inside field '") == 0 || e.find("field '") == 0)
          << io::toString(kind) << " cut to " << n << " bytes: " << e;
    }
  }
}

TEST(RosWire, ABagMessageWithADamagedLengthIsRefusedNamingTheFileAndTheMessage) {
  test::TempDir dir;
  const std::string path = dir.file("damaged.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);  // uncompressed: the message bytes are in the file
    core::JointStateSample j;
    j.names = {"MARKER_JOINT"};
    j.positions = {0.5};
    bag.write("/joint_states", ros::Time(100, 0), io::detail::toRos(j));
    bag.close();
  }
  std::string bytes = core::readFile(path);
  const auto at = bytes.find("MARKER_JOINT");
  ASSERT_NE(at, std::string::npos);
  // The position list's length follows the name: 4 billion doubles claimed.
  const std::uint32_t huge = 0xf0000000u;
  std::memcpy(bytes.data() + at + 12, &huge, 4);
  test::writeText(path, bytes);

  const std::string e = test::errorOf([&] {
    const io::LogReader log(path);
    io::LogStream s = log.stream({"/joint_states"});
    while (s.next()) {
    }
  });
  EXPECT_THAT(e, HasSubstr(path + ": message 0 on /joint_states (sensor_msgs/JointState): truncated or corrupt bag "
                                  "(field 'position' says 4026531840 elements of 8 bytes"));
}
