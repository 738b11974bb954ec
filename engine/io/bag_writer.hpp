#pragma once
// Writing ROS1 bags from engine records (simulated logs, test fixtures, exported runs).
// Each record becomes the standard ROS message a real driver publishes; LidarScan is
// encoded in one of three real drivers' PointCloud2 field layouts. The file appears
// atomically: it is written next to the target and renamed into place by close().

#include <memory>
#include <string>
#include <vector>

#include "engine/core/sensor_data.hpp"
#include "engine/core/stamp.hpp"

namespace adit::io {

enum class BagCompression { None, LZ4, BZ2 };
const char* toString(BagCompression c);  ///< "none", "lz4", "bz2"

/// How LidarScan is encoded to PointCloud2.
enum class CloudFieldLayout {
  Ouster,        ///< x y z (pad) intensity f32, t u32 ns since header stamp, reflectivity u16, ring u16, ambient, range
  Velodyne,      ///< x y z intensity f32, ring u16, time f32 s relative to header stamp (point_step 22)
  TimestampF64,  ///< x y z intensity f32, timestamp f64 absolute s, ring u16 (Hesai style)
};

class LogWriter {
 public:
  /// Writes to a temporary file next to `path`; close() renames it into place (atomic, see
  /// core::writeViaTempPath semantics). If the writer is destroyed without close(), the
  /// temporary file is removed. Throws core::Error naming `path` on any failure.
  explicit LogWriter(const std::string& path, BagCompression compression = BagCompression::LZ4);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  /// sensor_msgs/PointCloud2; organised (height x width) when scan.height * scan.width
  /// equals the number of points, else one row.
  void write(const std::string& topic, core::Stamp receive_time, const core::LidarScan& scan, CloudFieldLayout layout);
  void write(const std::string& topic, core::Stamp receive_time, const core::ImuSample& m);  ///< sensor_msgs/Imu
  void write(const std::string& topic, core::Stamp receive_time,
             const core::LaserScan2D& m);  ///< sensor_msgs/LaserScan
  void write(const std::string& topic, core::Stamp receive_time, const core::OdometrySample& m);  ///< nav_msgs/Odometry
  /// tf2_msgs/TFMessage (use for /tf and /tf_static)
  void write(const std::string& topic, core::Stamp receive_time, const std::vector<core::TransformStamped>& tfs);
  void write(const std::string& topic, core::Stamp receive_time,
             const core::JointStateSample& m);  ///< sensor_msgs/JointState
  void write(const std::string& topic, core::Stamp receive_time, const core::ModeSample& m);  ///< std_msgs/String
  /// Finishes the bag and renames it into place. Further writes throw.
  void close();

  const std::string& path() const { return path_; }

 private:
  struct Impl;
  std::string path_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace adit::io
