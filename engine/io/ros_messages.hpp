#pragma once
// Internal to engine/io (includes ROS headers): the small ROS messages <-> engine records.
// Imu, LaserScan, Odometry, TFMessage, JointState, String (vehicle mode). Decoders throw
// core::Error("", "", reason) on inconsistent messages; frame ids lose a leading '/'.

#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <vector>

#include "engine/core/sensor_data.hpp"

namespace adit::io::detail {

core::ImuSample fromRos(const sensor_msgs::Imu& msg);
core::LaserScan2D fromRos(const sensor_msgs::LaserScan& msg);
core::OdometrySample fromRos(const nav_msgs::Odometry& msg);
std::vector<core::TransformStamped> fromRos(const tf2_msgs::TFMessage& msg);
core::JointStateSample fromRos(const sensor_msgs::JointState& msg);
/// std_msgs/String has no header: the mode's stamp is the receive time.
core::ModeSample fromRos(const std_msgs::String& msg, core::Stamp receive_time);

sensor_msgs::Imu toRos(const core::ImuSample& m);
sensor_msgs::LaserScan toRos(const core::LaserScan2D& m);
nav_msgs::Odometry toRos(const core::OdometrySample& m);
tf2_msgs::TFMessage toRos(const std::vector<core::TransformStamped>& tfs);
sensor_msgs::JointState toRos(const core::JointStateSample& m);
std_msgs::String toRos(const core::ModeSample& m);

}  // namespace adit::io::detail
