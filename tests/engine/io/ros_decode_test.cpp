// Adit's decoders of ROS messages on values no driver sends: refused with a clear reason, or
// decoded without undefined behaviour. The first input is what the fuzz target
// adit_fuzz_ros_laserscan found (tests/fuzz); the clouds are the fuzzer's findings rebuilt by hand.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <limits>

#include "engine/core/error.hpp"
#include "engine/io/ros_decode.hpp"
#include "engine/io/ros_pointcloud2.hpp"
#include "engine/io/ros_wire.hpp"
#include "tests/support/error_text.hpp"

using namespace adit;
using io::MessageKind;
using ::testing::HasSubstr;

namespace {

std::string decodeError(MessageKind kind, const std::vector<std::uint8_t>& bytes) {
  try {
    return test::errorOf([&] { io::detail::decodeSerialized(kind, bytes.data(), bytes.size(), core::Stamp{}); });
  } catch (const io::detail::WireError& e) {
    return e.what();
  }
}

// A 4-point Ouster cloud as the driver sends it.
sensor_msgs::PointCloud2 ousterCloud() {
  core::LidarScan s;
  s.stamp = core::Stamp::fromSeconds(100);
  s.frame_id = "os_sensor";
  for (int i = 0; i < 4; ++i) {
    core::LidarPoint p;
    p.position = Eigen::Vector3f(1.f + i, 2.f, 0.5f);
    s.points.push_back(p);
  }
  return io::detail::toRos(s, io::CloudFieldLayout::Ouster);
}

void setFloat64(sensor_msgs::PointCloud2& c, std::size_t point, std::uint32_t offset, double v) {
  std::memcpy(c.data.data() + point * c.point_step + offset, &v, sizeof v);
}

}  // namespace

TEST(RosDecode, ALaserScanWhoseAnglesGiveMoreBeamsThanAnIntegerHoldsIsRefusedWithTheCount) {
  // 57 bytes: a tiny angle_increment makes the beam count about 1e40; printing it as an
  // integer was undefined behaviour.
  const std::vector<std::uint8_t> bytes = {
      0x00, 0x04, 0x00, 0x00, 0x00, 0x0f, 0xac, 0x04, 0x0f, 0xac, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
      0xb7, 0x00, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x04, 0x00, 0x00,
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};
  EXPECT_THAT(decodeError(MessageKind::LaserScan, bytes), HasSubstr("LaserScan has 0 ranges but its angles give "));
}

TEST(RosDecode, ACloudWithRowsButNoColumnsDecodesToNoPoints) {
  sensor_msgs::PointCloud2 c = ousterCloud();
  c.height = 3, c.width = 0;
  c.data.clear();  // walking its rows stepped a null pointer
  const core::LidarScan s = io::detail::fromRos(c);
  EXPECT_TRUE(s.points.empty());
}

TEST(RosDecode, ACloudWithFloat64CoordinatesBeyondAFloatDropsThosePoints) {
  sensor_msgs::PointCloud2 c = ousterCloud();
  c.fields[0].datatype = sensor_msgs::PointField::FLOAT64;  // x now reads 8 bytes at offset 0
  for (std::size_t k = 0; k < 4; ++k) setFloat64(c, k, 0, k == 2 ? 1e300 : 1.5);
  const core::LidarScan s = io::detail::fromRos(c);
  EXPECT_EQ(s.points.size(), 3u);
  EXPECT_EQ(s.dropped_non_finite, 1u);
}

TEST(RosDecode, ACloudWhosePointTimesLieFarFromItsStampIsRefusedWithTheTimes) {
  sensor_msgs::PointCloud2 c = ousterCloud();
  for (auto& f : c.fields)
    if (f.name == "t") f.datatype = sensor_msgs::PointField::FLOAT64, f.name = "timestamp";
  for (auto& f : c.fields)
    if (f.name == "timestamp") setFloat64(c, 1, f.offset, 1e300);
  EXPECT_THAT(test::errorOf([&] { io::detail::fromRos(c); }),
              HasSubstr("PointCloud2 has per-point times from 0 to 1e+300 s from its header stamp; a scan's points lie "
                        "within 1e+06 s"));
}
