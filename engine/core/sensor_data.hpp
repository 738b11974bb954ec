#pragma once
// Engine-side sensor records, decoded from (or encoded to) ROS1 messages by engine/io.
// Plain structs, SI units, time as core::Stamp. Frame ids are kept as strings so that
// extrinsics can be looked up in a TransformTree.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/pose.hpp"
#include "engine/core/stamp.hpp"

namespace adit::core {

/// One LiDAR return. `time_offset` is seconds after the scan's start stamp (>= 0).
struct LidarPoint {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  ///< [m] in the sensor frame
  float intensity = 0.f;
  float time_offset = 0.f;  ///< [s] since LidarScan::stamp
  std::uint16_t ring = 0;   ///< laser index, 0 when the driver gives none
};

/// The per-point layout a driver used in its PointCloud2 fields.
enum class LidarLayout {
  Unknown,       ///< x y z only (no per-point time)
  Ouster,        ///< x y z intensity t(uint32 ns) ring
  Velodyne,      ///< x y z intensity ring time(float32 s, relative)
  TimestampF64,  ///< Hesai / Livox style: timestamp(float64 s, absolute or relative)
};
const char* toString(LidarLayout layout);

struct LidarScan {
  Stamp stamp;  ///< time of the first point (the scan start)
  std::string frame_id;
  std::vector<LidarPoint> points;
  LidarLayout layout = LidarLayout::Unknown;
  std::uint32_t height = 1;            ///< rows of the organised cloud (rings) as recorded
  std::uint32_t width = 0;             ///< columns as recorded
  std::size_t dropped_non_finite = 0;  ///< NaN/Inf points removed while decoding
};

struct ImuSample {
  Stamp stamp;
  std::string frame_id;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  bool has_orientation = false;                                   ///< false when orientation_covariance[0] == -1
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();     ///< [rad/s]
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();  ///< [m/s^2], gravity included
};

/// A planar laser scan (sensor_msgs/LaserScan).
struct LaserScan2D {
  Stamp stamp;
  std::string frame_id;
  float angle_min = 0, angle_max = 0, angle_increment = 0;  ///< [rad]
  float time_increment = 0, scan_time = 0;                  ///< [s]
  float range_min = 0, range_max = 0;                       ///< [m]
  std::vector<float> ranges;                                ///< [m]; may hold NaN/Inf as drivers send them
  std::vector<float> intensities;                           ///< empty or ranges.size()
};

struct OdometrySample {
  Stamp stamp;
  std::string frame_id;        ///< e.g. "odom"
  std::string child_frame_id;  ///< e.g. "base_link"
  Pose3 pose = Pose3::Identity();
  Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();  ///< vx vy vz wx wy wz, child frame
  Eigen::Matrix<double, 6, 6> pose_covariance = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> twist_covariance = Eigen::Matrix<double, 6, 6>::Zero();
};

struct TransformStamped {
  Stamp stamp;
  std::string parent_frame;
  std::string child_frame;
  Pose3 transform = Pose3::Identity();  ///< maps child-frame points into the parent frame
};

struct JointStateSample {
  Stamp stamp;
  std::vector<std::string> names;
  std::vector<double> positions;   ///< [rad] or [m]
  std::vector<double> velocities;  ///< empty or names.size()
  std::vector<double> efforts;     ///< empty or names.size()
};

/// Vehicle mode as a string message ("navigating", "loading", "dumping").
struct ModeSample {
  Stamp stamp;
  std::string mode;
};

}  // namespace adit::core
