// The sample log the demo and the CLI tests run on: every topic is recognised, and its
// data agree with the corridor it was cast against.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/angles.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/io/bag_reader.hpp"
#include "tests/support/sample_bag.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using namespace adit::io;
namespace sb = adit::test::sample_bag;

namespace {

class SampleBag : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    test::writeSampleBag(dir_->file("sample.bag"));
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string path() { return dir_->file("sample.bag"); }
  static test::TempDir* dir_;
};
test::TempDir* SampleBag::dir_ = nullptr;

/// base_link in odom at time t: the vehicle drives along +x at kSpeed from the origin.
core::Pose3 baseAt(core::Stamp t) { return core::makePose3(sb::kSpeed * (t - sb::kStart).seconds(), 0, 0, 0, 0, 0); }

/// Distance of an odom-frame point to the nearest corridor surface.
double offSurface(const Eigen::Vector3d& p) {
  return std::min({std::abs(std::abs(p.y()) - sb::kHalfWidth), std::abs(p.z()), std::abs(p.z() - sb::kCeiling)});
}

}  // namespace

TEST_F(SampleBag, EveryTopicIsRecognisedWithDetails) {
  const LogReader reader(path());
  ASSERT_EQ(reader.topics().size(), 8u);
  for (const auto& t : reader.topics()) {
    EXPECT_NE(t.kind, MessageKind::Other) << t.name;
    EXPECT_FALSE(t.details.empty()) << t.name;
    EXPECT_EQ(t.details.find("cannot decode"), std::string::npos) << t.details;
  }
  EXPECT_EQ(reader.topic(sb::kCloudTopic)->details, "3D LiDAR 16 x 256, ouster (t uint32 ns, ring), 0.0996 s sweep");
  EXPECT_EQ(reader.topic(sb::kImuTopic)->details, "IMU, orientation: no");
  EXPECT_EQ(reader.topic(sb::kScanFrontTopic)->details, "2D LiDAR 761 beams, 190.0 deg, 0.25 deg step, range 0.5-80 m");
  EXPECT_EQ(reader.topic(sb::kScanRearTopic)->details, reader.topic(sb::kScanFrontTopic)->details);
  EXPECT_EQ(reader.topic(sb::kOdomTopic)->details, "odometry odom -> base_link");
  EXPECT_EQ(reader.topic(sb::kTfStaticTopic)->details,
            "static transforms: 4 (base_link->imu_link, base_link->laser_front, base_link->laser_rear, "
            "base_link->os_sensor)");
  EXPECT_EQ(reader.topic(sb::kJointTopic)->details, "joint state: articulation");
  EXPECT_EQ(reader.topic(sb::kModeTopic)->details, "vehicle mode: navigating, loading");
}

TEST_F(SampleBag, CountsRatesAndFramesMatchTheRecording) {
  const LogReader reader(path());
  struct Want {
    const char* topic;
    std::size_t count;
    double rate;
    const char* frame;
  };
  for (const Want& w :
       {Want{sb::kCloudTopic, sb::kClouds, 10, "os_sensor"}, Want{sb::kImuTopic, sb::kImu, 200, "imu_link"},
        Want{sb::kScanFrontTopic, sb::kScans, 25, "laser_front"},
        Want{sb::kScanRearTopic, sb::kScans, 25, "laser_rear"}, Want{sb::kOdomTopic, sb::kOdom, 20, "odom"},
        Want{sb::kJointTopic, sb::kJoints, 20, ""}, Want{sb::kModeTopic, sb::kModes, 2, ""},
        Want{sb::kTfStaticTopic, 1, 0, ""}}) {
    const TopicInfo* t = reader.topic(w.topic);
    ASSERT_TRUE(t) << w.topic;
    EXPECT_EQ(t->count, w.count) << w.topic;
    EXPECT_NEAR(t->rate_hz, w.rate, 1e-6) << w.topic;
    EXPECT_EQ(t->frame_id, w.frame) << w.topic;
  }
  EXPECT_EQ(reader.startTime(), sb::kStart);
  EXPECT_NEAR((reader.endTime() - reader.startTime()).seconds(), sb::kDuration, 0.05);
  EXPECT_EQ(reader.compression(), "lz4");
}

TEST_F(SampleBag, CloudPointsLieOnTheCorridorWithTheirColumnTimes) {
  const LogReader reader(path());
  const core::TransformTree tree = reader.staticTransforms();
  ASSERT_EQ(tree.size(), 4u);
  const core::Pose3 base_from_lidar = tree.lookup("base_link", "os_sensor");
  LogStream s = reader.stream({sb::kCloudTopic});
  EXPECT_EQ(s.total(), sb::kClouds);
  std::size_t clouds = 0;
  while (auto r = s.next()) {
    const auto& scan = std::get<core::LidarScan>(r->message);
    EXPECT_EQ(scan.points.size() + scan.dropped_non_finite, std::size_t{sb::kRings} * sb::kColumns);
    EXPECT_GT(scan.dropped_non_finite, 0u);  // near-horizontal rays along the corridor return nothing
    EXPECT_EQ(scan.stamp, sb::kStart + core::Duration::fromSeconds(0.1 * clouds));
    double worst = 0, worst_time = 0;
    for (const auto& p : scan.points) {
      const core::Stamp t = scan.stamp + core::Duration::fromSeconds(p.time_offset);
      const Eigen::Vector3d q = baseAt(t) * base_from_lidar * p.position.cast<double>();
      worst = std::max(worst, offSurface(q));
      // Columns fire counter-clockwise from azimuth 0 across the 0.1 s sweep.
      double azimuth = std::atan2(p.position.y(), p.position.x());
      if (azimuth < -1e-6) azimuth += 2 * core::kPi;
      worst_time = std::max(worst_time, std::abs(p.time_offset - 0.1 * azimuth / (2 * core::kPi)));
    }
    EXPECT_LT(worst, 1e-3) << "cloud " << clouds;
    EXPECT_LT(worst_time, 1e-6) << "cloud " << clouds;
    ++clouds;
  }
  EXPECT_EQ(clouds, sb::kClouds);
}

TEST_F(SampleBag, LaserRangesHitTheWalls) {
  const LogReader reader(path());
  LogStream s = reader.stream({sb::kScanFrontTopic, sb::kScanRearTopic});
  std::size_t scans = 0;
  while (auto r = s.next()) {
    const auto& scan = std::get<core::LaserScan2D>(r->message);
    ASSERT_EQ(scan.ranges.size(), 761u);
    EXPECT_EQ(scan.intensities.size(), r->topic == sb::kScanFrontTopic ? 761u : 0u);
    std::size_t finite = 0;
    for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
      if (!std::isfinite(scan.ranges[b])) continue;
      ++finite;
      const double a = scan.angle_min + b * static_cast<double>(scan.angle_increment);
      EXPECT_NEAR(std::abs(scan.ranges[b] * std::sin(a)), sb::kHalfWidth, 1e-4);
    }
    EXPECT_GT(finite, 700u);
    ++scans;
  }
  EXPECT_EQ(scans, 2 * sb::kScans);
}

TEST_F(SampleBag, OdometryModesAndJointsFollowTheScript) {
  const LogReader reader(path());
  LogStream s = reader.stream({sb::kOdomTopic, sb::kModeTopic, sb::kJointTopic});
  std::vector<std::string> modes;
  std::size_t odoms = 0;
  while (auto r = s.next()) {
    if (const auto* o = std::get_if<core::OdometrySample>(&r->message)) {
      EXPECT_NEAR(o->pose.translation().x(), sb::kSpeed * (o->stamp - sb::kStart).seconds(), 1e-9);
      EXPECT_EQ(o->twist(0), sb::kSpeed);
      ++odoms;
    } else if (const auto* m = std::get_if<core::ModeSample>(&r->message)) {
      modes.push_back(m->mode);
      EXPECT_EQ(m->mode, (m->stamp - sb::kStart).seconds() < sb::kLoadingFrom ? "navigating" : "loading");
    } else {
      EXPECT_EQ(std::get<core::JointStateSample>(r->message).names, std::vector<std::string>{"articulation"});
    }
  }
  EXPECT_EQ(odoms, sb::kOdom);
  ASSERT_EQ(modes.size(), sb::kModes);
  EXPECT_EQ(modes.front(), "navigating");
  EXPECT_EQ(modes.back(), "loading");
}

TEST_F(SampleBag, IsTheSameBytesEveryTime) {
  test::writeSampleBag(dir_->file("again.bag"));
  EXPECT_TRUE(core::readFile(dir_->file("again.bag")) == core::readFile(path()));
}

TEST_F(SampleBag, WritesWithEveryCompression) {
  for (auto [c, name] : {std::pair{BagCompression::BZ2, "bz2"}, std::pair{BagCompression::None, "none"}}) {
    test::writeSampleBag(dir_->file(std::string(name) + ".bag"), c);
    const LogReader reader(dir_->file(std::string(name) + ".bag"));
    EXPECT_EQ(reader.compression(), name);
    EXPECT_EQ(reader.messageCount(), LogReader(path()).messageCount());
  }
}
