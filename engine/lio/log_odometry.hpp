#pragma once
// The LiDAR-inertial odometry run over a log: picks the LiDAR and IMU topics, looks up the
// extrinsics in /tf_static (or takes them from the parameters), and feeds scans and IMU
// samples in time order, each scan once the IMU has passed its end. Shared by `adit slam`
// and `adit correct`.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/progress.hpp"
#include "engine/lio/odometry.hpp"

namespace adit::io {
class LogReader;
}

namespace adit::lio {

struct Extrinsics {
  core::Pose3 imu_lidar = core::Pose3::Identity(), imu_base = core::Pose3::Identity();
  std::string lidar_frame, imu_frame, base_frame;
};

class LogOdometry {
 public:
  /// Throws core::Error for logs it cannot use (no LiDAR, IMU requested but absent, clocks
  /// that do not overlap, missing extrinsics), naming the file and what is missing.
  LogOdometry(const std::string& logPath, const OdometryParams& params);
  ~LogOdometry();

  /// The deskewed, downsampled points of a scan in the IMU frame at its end time.
  using ScanPoints = std::vector<Eigen::Vector3d>;
  /// Runs over the whole log; onScan sees every scan pose, in strictly increasing time, with
  /// its deskewed scan. Checks progress for cancel. A moving start's scans are held until the
  /// filter has learnt the gyro bias (odometry.moving_start_settle); the attitudes before
  /// odometry.moving_start_anchor are then carried back from the filter's there by the gyro.
  /// The first updates, against a map of one or two scans and with the velocity unknown, tilt
  /// the filter by a few tenths of a degree, and every later pose is measured from the first.
  void run(core::Progress& progress, const std::function<void(const ScanResult&, const ScanPoints&)>& onScan);
  /// How many first poses run() carried back (0: a standing start, or settling turned off).
  std::size_t settledPoses() const { return settled_poses_; }

  const io::LogReader& log() const { return *log_; }
  /// Messages on the LiDAR topic (for progress).
  std::size_t scanCount() const;
  const std::string& lidarTopic() const { return lidar_topic_; }
  const std::string& imuTopic() const { return imu_topic_; }
  const Extrinsics& extrinsics() const { return extrinsics_; }
  const Odometry& odometry() const { return *odometry_; }

 private:
  OdometryParams params_;
  std::unique_ptr<io::LogReader> log_;
  std::string lidar_topic_, imu_topic_;
  Extrinsics extrinsics_;
  std::unique_ptr<Odometry> odometry_;
  std::size_t settled_poses_ = 0;
};

}  // namespace adit::lio
