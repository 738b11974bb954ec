// Hand-made ROS messages (as other tools write them) decode to the engine records:
// REP 145 orientation flag, row-major covariances, tf1-style frame ids.
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <tf2_msgs/TFMessage.h>

#include "engine/core/error.hpp"
#include "engine/io/bag_reader.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using namespace adit::io;

namespace {

template <class M>
Message readBack(const test::TempDir& dir, const std::string& topic, const M& msg) {
  const std::string path = dir.file("msg.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    bag.write(topic, ros::Time(100, 0), msg);
  }
  LogStream s = LogReader(path).stream({topic});
  return s.next()->message;
}

}  // namespace

TEST(BagRosMessages, ImuOrientationFollowsRep145) {
  test::TempDir dir;
  sensor_msgs::Imu imu;
  imu.header.stamp = ros::Time(99, 5);
  imu.orientation.w = 1;
  imu.orientation_covariance[0] = -1;
  EXPECT_FALSE(std::get<core::ImuSample>(readBack(dir, "/imu", imu)).has_orientation);
  imu.orientation_covariance[0] = 0.01;
  imu.orientation.w = 0;
  imu.orientation.z = 2;  // not unit: normalised
  const auto m = std::get<core::ImuSample>(readBack(dir, "/imu", imu));
  EXPECT_TRUE(m.has_orientation);
  EXPECT_TRUE(m.orientation.isApprox(Eigen::Quaterniond(0, 0, 0, 1), 1e-15));
  EXPECT_EQ(m.stamp, core::Stamp::fromSecNsec(99, 5));
  imu.orientation.z = 0;  // all zero: drivers that have no orientation
  EXPECT_FALSE(std::get<core::ImuSample>(readBack(dir, "/imu", imu)).has_orientation);
}

TEST(BagRosMessages, OdometryCovariancesAreRowMajor) {
  test::TempDir dir;
  nav_msgs::Odometry odom;
  odom.header.frame_id = "/odom";
  odom.child_frame_id = "base_link";
  odom.pose.pose.orientation.w = 1;
  odom.pose.covariance[1] = 7;   // row 0, column 1
  odom.twist.covariance[6] = 9;  // row 1, column 0
  odom.twist.twist.angular.z = 0.5;
  const auto o = std::get<core::OdometrySample>(readBack(dir, "/odom", odom));
  EXPECT_EQ(o.pose_covariance(0, 1), 7);
  EXPECT_EQ(o.pose_covariance(1, 0), 0);
  EXPECT_EQ(o.twist_covariance(1, 0), 9);
  EXPECT_EQ(o.twist(5), 0.5);
  EXPECT_EQ(o.frame_id, "odom");
}

TEST(BagRosMessages, TransformFramesLoseTheLeadingSlash) {
  test::TempDir dir;
  tf2_msgs::TFMessage tf;
  geometry_msgs::TransformStamped t;
  t.header.frame_id = "/base_link";
  t.child_frame_id = "/laser";
  t.transform.translation.x = 1.5;
  t.transform.rotation.w = 1;
  tf.transforms.push_back(t);
  const auto tfs = std::get<std::vector<core::TransformStamped>>(readBack(dir, "/tf", tf));
  ASSERT_EQ(tfs.size(), 1u);
  EXPECT_EQ(tfs[0].parent_frame, "base_link");
  EXPECT_EQ(tfs[0].child_frame, "laser");
  EXPECT_EQ(tfs[0].transform.translation().x(), 1.5);
}

TEST(BagRosMessages, TransformWithZeroQuaternionIsAnError) {
  test::TempDir dir;
  tf2_msgs::TFMessage tf;
  geometry_msgs::TransformStamped t;
  t.header.frame_id = "a";
  t.child_frame_id = "b";
  tf.transforms.push_back(t);
  try {
    readBack(dir, "/tf", tf);
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.record(), "message 0 on /tf (tf2_msgs/TFMessage)");
    EXPECT_EQ(e.reason(), "transform has an invalid quaternion");
  }
}

TEST(BagRosMessages, MixedChunkCompressionsAreListed) {
  test::TempDir dir;
  const std::string path = dir.file("mixed.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    bag.setChunkThreshold(1);  // one message per chunk
    sensor_msgs::Imu imu;
    bag.setCompression(rosbag::compression::BZ2);
    bag.write("/imu", ros::Time(100, 0), imu);
    bag.setCompression(rosbag::compression::LZ4);
    bag.write("/imu", ros::Time(101, 0), imu);
  }
  EXPECT_EQ(LogReader(path).compression(), "lz4, bz2");
}
