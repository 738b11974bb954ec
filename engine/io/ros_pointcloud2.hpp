#pragma once
// Internal to engine/io (includes ROS headers): sensor_msgs/PointCloud2 <-> core::LidarScan,
// for the field layouts of real drivers (Ouster, Velodyne, Hesai/Livox timestamp).

#include <sensor_msgs/PointCloud2.h>

#include "engine/core/sensor_data.hpp"
#include "engine/io/bag_writer.hpp"

namespace adit::io::detail {

/// Finds fields by name and reads them by datatype. Drops NaN/Inf and (0,0,0) points
/// (counted in dropped_non_finite); normalises per-point times so the earliest is 0 and
/// LidarScan::stamp is that point's time. Throws core::Error("", "", reason) on a malformed cloud.
core::LidarScan fromRos(const sensor_msgs::PointCloud2& msg);

sensor_msgs::PointCloud2 toRos(const core::LidarScan& scan, CloudFieldLayout layout);

}  // namespace adit::io::detail
