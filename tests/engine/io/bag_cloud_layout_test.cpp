// PointCloud2 as real drivers publish it (Ouster, Velodyne, Hesai/Livox): fields found by
// name, read by datatype, per-point times normalised to the earliest point.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/PointCloud2.h>

#include <cstring>
#include <limits>

#include "engine/io/bag_reader.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using namespace adit::io;
using sensor_msgs::PointField;

namespace {

struct FieldSpec {
  const char* name;
  std::uint32_t offset;
  std::uint8_t datatype;
};

/// A cloud with the given fields, `width` x `height` points and `row_pad` bytes after each row.
class CloudBuilder {
 public:
  CloudBuilder(const std::vector<FieldSpec>& fields, std::uint32_t point_step, std::uint32_t width,
               std::uint32_t height = 1, std::uint32_t row_pad = 0) {
    for (const auto& f : fields) {
      PointField pf;
      pf.name = f.name;
      pf.offset = f.offset;
      pf.datatype = f.datatype;
      pf.count = 1;
      msg.fields.push_back(pf);
    }
    msg.header.stamp = ros::Time(1700000000, 100000000);
    msg.header.frame_id = "lidar";
    msg.width = width;
    msg.height = height;
    msg.point_step = point_step;
    msg.row_step = point_step * width + row_pad;
    msg.data.assign(std::size_t{msg.row_step} * height, 0);
  }
  /// Sets field `name` of point i (row-major) to v, stored as T.
  template <class T>
  CloudBuilder& set(std::uint32_t i, const std::string& name, T v) {
    for (const auto& f : msg.fields) {
      if (f.name != name) continue;
      const std::size_t at = std::size_t{i / msg.width} * msg.row_step + (i % msg.width) * msg.point_step + f.offset;
      std::memcpy(msg.data.data() + at, &v, sizeof(T));
      return *this;
    }
    throw std::runtime_error("no field " + name);
  }
  CloudBuilder& xyz(std::uint32_t i, float x, float y, float z) { return set(i, "x", x).set(i, "y", y).set(i, "z", z); }

  sensor_msgs::PointCloud2 msg;
};

const std::vector<FieldSpec> kXyz = {
    {"x", 0, PointField::FLOAT32}, {"y", 4, PointField::FLOAT32}, {"z", 8, PointField::FLOAT32}};

std::vector<FieldSpec> withXyz(std::vector<FieldSpec> more) {
  more.insert(more.begin(), kXyz.begin(), kXyz.end());
  return more;
}

core::LidarScan readBack(const test::TempDir& dir, const sensor_msgs::PointCloud2& msg) {
  const std::string path = dir.file("cloud.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    bag.write("/points", ros::Time(1700000001, 0), msg);
  }
  LogStream s = LogReader(path).stream({"/points"});
  return std::get<core::LidarScan>(s.next()->message);
}

const core::Stamp kHeader = core::Stamp::fromSecNsec(1700000000, 100000000);
core::Stamp plus(double s) { return kHeader + core::Duration::fromSeconds(s); }

}  // namespace

TEST(BagCloudLayout, OusterNanosecondTimesWithUint8Ring) {
  test::TempDir dir;
  CloudBuilder c(
      withXyz({{"intensity", 16, PointField::FLOAT32}, {"t", 20, PointField::UINT32}, {"ring", 24, PointField::UINT8}}),
      32, 3);
  c.xyz(0, 1, 2, 3).set(0, "t", std::uint32_t{5000}).set(0, "ring", std::uint8_t{7}).set(0, "intensity", 40.f);
  c.xyz(1, 4, 5, 6).set(1, "t", std::uint32_t{1000}).set(1, "ring", std::uint8_t{0});
  c.xyz(2, 7, 8, 9).set(2, "t", std::uint32_t{3000}).set(2, "ring", std::uint8_t{255});
  const auto scan = readBack(dir, c.msg);
  EXPECT_EQ(scan.layout, core::LidarLayout::Ouster);
  EXPECT_EQ(scan.frame_id, "lidar");
  EXPECT_EQ(scan.stamp, kHeader + core::Duration{1000});  // the earliest point
  ASSERT_EQ(scan.points.size(), 3u);
  EXPECT_FLOAT_EQ(scan.points[0].time_offset, 4e-6f);
  EXPECT_FLOAT_EQ(scan.points[1].time_offset, 0.f);
  EXPECT_FLOAT_EQ(scan.points[2].time_offset, 2e-6f);
  EXPECT_EQ(scan.points[0].ring, 7);
  EXPECT_EQ(scan.points[2].ring, 255);
  EXPECT_EQ(scan.points[0].intensity, 40.f);
  EXPECT_EQ(scan.points[2].position, Eigen::Vector3f(7, 8, 9));
}

TEST(BagCloudLayout, VelodyneNegativeTimesAreNormalised) {
  test::TempDir dir;
  // Some Velodyne drivers stamp the cloud at the end of the sweep: times run -0.1 .. 0.
  CloudBuilder c(withXyz({{"intensity", 12, PointField::FLOAT32},
                          {"ring", 16, PointField::UINT16},
                          {"time", 18, PointField::FLOAT32}}),
                 22, 3);
  c.xyz(0, 1, 0, 0).set(0, "time", -0.1f).set(0, "ring", std::uint16_t{31});
  c.xyz(1, 0, 1, 0).set(1, "time", -0.05f);
  c.xyz(2, 0, 0, 1).set(2, "time", 0.f);
  const auto scan = readBack(dir, c.msg);
  EXPECT_EQ(scan.layout, core::LidarLayout::Velodyne);
  EXPECT_NEAR(static_cast<double>((scan.stamp - kHeader).ns), -1e8, 10.0);
  EXPECT_NEAR(scan.points[0].time_offset, 0.0, 1e-7);
  EXPECT_NEAR(scan.points[1].time_offset, 0.05, 1e-7);
  EXPECT_NEAR(scan.points[2].time_offset, 0.1, 1e-7);
  EXPECT_EQ(scan.points[0].ring, 31);
}

TEST(BagCloudLayout, AbsoluteFloat64TimestampsBecomeOffsetsFromTheEarliestPoint) {
  test::TempDir dir;
  CloudBuilder c(withXyz({{"intensity", 12, PointField::FLOAT32},
                          {"timestamp", 16, PointField::FLOAT64},
                          {"ring", 24, PointField::UINT16}}),
                 32, 3);
  // Header stamped at the sweep's end, points from 0.1 s before.
  c.xyz(0, 1, 0, 0).set(0, "timestamp", 1700000000.0);
  c.xyz(1, 0, 1, 0).set(1, "timestamp", 1700000000.05);
  c.xyz(2, 0, 0, 1).set(2, "timestamp", 1700000000.1);
  const auto scan = readBack(dir, c.msg);
  EXPECT_EQ(scan.layout, core::LidarLayout::TimestampF64);
  EXPECT_NEAR(static_cast<double>((scan.stamp - core::Stamp::fromSecNsec(1700000000, 0)).ns), 0.0, 1000.0);
  EXPECT_NEAR(scan.points[0].time_offset, 0.0, 1e-6);
  EXPECT_NEAR(scan.points[1].time_offset, 0.05, 1e-6);
  EXPECT_NEAR(scan.points[2].time_offset, 0.1, 1e-6);
}

TEST(BagCloudLayout, RelativeFloat64TimestampsAreOffsetsFromTheHeader) {
  test::TempDir dir;
  CloudBuilder c(withXyz({{"timestamp", 16, PointField::FLOAT64}}), 24, 3);
  c.xyz(0, 1, 0, 0).set(0, "timestamp", 0.025);
  c.xyz(1, 0, 1, 0).set(1, "timestamp", 0.005);
  c.xyz(2, 0, 0, 1).set(2, "timestamp", 0.015);
  const auto scan = readBack(dir, c.msg);
  EXPECT_EQ(scan.stamp, plus(0.005));
  EXPECT_NEAR(scan.points[0].time_offset, 0.02, 1e-9);
  EXPECT_NEAR(scan.points[1].time_offset, 0.0, 1e-9);
  EXPECT_NEAR(scan.points[2].time_offset, 0.01, 1e-9);
}

TEST(BagCloudLayout, AnyFieldDatatypeIsReadByItsPointFieldType) {
  test::TempDir dir;
  CloudBuilder c({{"x", 0, PointField::INT16},
                  {"y", 2, PointField::FLOAT64},
                  {"z", 10, PointField::INT8},
                  {"intensity", 11, PointField::UINT8},
                  {"ring", 12, PointField::INT32},
                  {"time", 16, PointField::FLOAT64}},
                 24, 2);
  c.set(0, "x", std::int16_t{-300}).set(0, "y", 2.5).set(0, "z", std::int8_t{-7});
  c.set(0, "intensity", std::uint8_t{200}).set(0, "ring", std::int32_t{12}).set(0, "time", 0.0);
  c.set(1, "x", std::int16_t{1}).set(1, "y", -0.125).set(1, "z", std::int8_t{0});
  c.set(1, "ring", std::int32_t{-4}).set(1, "time", 0.002);  // a negative ring clamps to 0
  const auto scan = readBack(dir, c.msg);
  ASSERT_EQ(scan.points.size(), 2u);
  EXPECT_EQ(scan.points[0].position, Eigen::Vector3f(-300, 2.5f, -7));
  EXPECT_EQ(scan.points[0].intensity, 200.f);
  EXPECT_EQ(scan.points[0].ring, 12);
  EXPECT_EQ(scan.points[1].position, Eigen::Vector3f(1, -0.125f, 0));
  EXPECT_EQ(scan.points[1].ring, 0);
  EXPECT_NEAR(scan.points[1].time_offset, 0.002, 1e-9);
}

TEST(BagCloudLayout, OrganisedCloudWithRowPaddingUsesRowStepAndRowsAsRings) {
  test::TempDir dir;
  CloudBuilder c(kXyz, 12, 3, 2, 8);  // 2 rows of 3 points, 8 pad bytes after each row
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::uint32_t i = 0; i < 6; ++i) c.xyz(i, 1.f + i, 0, 0);
  c.xyz(4, nan, nan, nan);  // organised clouds keep invalid returns in place
  const auto scan = readBack(dir, c.msg);
  EXPECT_EQ(scan.height, 2u);
  EXPECT_EQ(scan.width, 3u);
  EXPECT_EQ(scan.dropped_non_finite, 1u);
  ASSERT_EQ(scan.points.size(), 5u);
  const float xs[] = {1, 2, 3, 4, 6};
  const std::uint16_t rings[] = {0, 0, 0, 1, 1};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(scan.points[i].position.x(), xs[i]) << i;
    EXPECT_EQ(scan.points[i].ring, rings[i]) << i;
  }
}

TEST(BagCloudLayout, XyzOnlyCloudHasNoTimesAndTheHeaderStamp) {
  test::TempDir dir;
  CloudBuilder c(kXyz, 12, 2);
  c.xyz(0, 1, 2, 3).xyz(1, 4, 5, 6);
  const auto scan = readBack(dir, c.msg);
  EXPECT_EQ(scan.layout, core::LidarLayout::Unknown);
  EXPECT_EQ(scan.stamp, kHeader);
  EXPECT_EQ(scan.points[1].time_offset, 0.f);
  EXPECT_EQ(scan.points[1].ring, 0);
}

TEST(BagCloudLayout, PointsWithNonFiniteTimesAreDroppedAndCounted) {
  test::TempDir dir;
  CloudBuilder c(withXyz({{"time", 12, PointField::FLOAT32}}), 16, 3);
  c.xyz(0, 1, 0, 0).set(0, "time", 0.01f);
  c.xyz(1, 2, 0, 0).set(1, "time", std::numeric_limits<float>::quiet_NaN());
  c.xyz(2, 3, 0, 0).set(2, "time", 0.02f);
  const auto scan = readBack(dir, c.msg);
  EXPECT_EQ(scan.dropped_non_finite, 1u);
  ASSERT_EQ(scan.points.size(), 2u);
  EXPECT_EQ(scan.stamp, plus(0.01));
  EXPECT_NEAR(scan.points[1].time_offset, 0.01, 1e-7);
}
