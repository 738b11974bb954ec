#pragma once
// LiDAR-inertial odometry, FAST-LIO2 class: IMU forward propagation, deskewing of every
// point to the scan's end time, and an iterated error-state Kalman update with
// point-to-plane residuals against an incremental voxel map. Without an IMU it runs
// LiDAR-only with a constant-velocity prediction. Feed IMU samples and scans in time
// order (the caller takes care that the IMU covers a scan before the scan is added).

#include <optional>
#include <string>
#include <vector>

#include "engine/core/pose.hpp"
#include "engine/core/sensor_data.hpp"
#include "engine/lio/lio_params.hpp"
#include "engine/lio/lio_state.hpp"
#include "engine/lio/plane_map.hpp"
#include "engine/lio/plane_update.hpp"
#include "engine/lio/voxel_map.hpp"

namespace adit::lio {

struct ScanResult {
  core::Stamp stamp;            ///< the scan's end time: the pose's time
  core::Pose3 imu_pose;         ///< T_world_imu
  core::Pose3 base_pose;        ///< T_world_base
  std::size_t raw_points = 0;   ///< returns in the message
  std::size_t used_points = 0;  ///< after range filter and downsampling
  UpdateReport update;
  double time_ms = 0;  ///< processing time of this scan
  bool first = false;  ///< the scan that started the map
};

/// Why scans were not used, counted (bad input is logged and skipped, never a crash).
struct SkipCounts {
  std::size_t before_init = 0;     ///< arrived before the IMU initialisation finished
  std::size_t time_backwards = 0;  ///< ended before the previous scan
  std::size_t too_few_points = 0;  ///< fewer valid points than min_points (blocked sensor)
  std::size_t imu_gaps = 0;        ///< scans whose IMU data had a gap over 0.1 s
  std::size_t imu_backwards = 0;   ///< IMU samples older than the previous one
};

/// The time of a scan's last point: the instant its pose refers to after deskewing.
core::Stamp scanEndTime(const core::LidarScan& scan);

class Odometry {
 public:
  /// T_imu_lidar: the LiDAR in the IMU frame; T_imu_base: the output body in the IMU frame.
  Odometry(const OdometryParams& params, const core::Pose3& T_imu_lidar, const core::Pose3& T_imu_base);

  void addImu(const core::ImuSample& sample);
  /// Returns the pose at the scan's end, or nothing when the scan was skipped (counted).
  std::optional<ScanResult> addScan(const core::LidarScan& scan);

  bool initialised() const { return initialised_; }
  /// Whether the start window was found still (false: initialised in motion).
  bool staticStart() const { return static_start_; }
  const LioState& state() const { return state_; }
  const VoxelMap& map() const { return map_; }
  const SkipCounts& skipped() const { return skipped_; }
  /// The last scan's deskewed, downsampled points in the IMU frame at its end time.
  const std::vector<Eigen::Vector3d>& lastScan() const { return last_points_; }
  /// Latest IMU stamp seen (for callers that wait for IMU coverage).
  std::optional<core::Stamp> latestImu() const;
  /// The IMU's attitude at each of `stamps` (increasing, none after `at`), carried back from
  /// attitude `R` at time `at` through the gyro less `gyroBias`. Needs the IMU samples since
  /// stamps.front(): those of the last odometry.start_settle + 1 s are kept.
  std::vector<Eigen::Matrix3d> attitudesBefore(const std::vector<core::Stamp>& stamps, core::Stamp at,
                                               const Eigen::Matrix3d& R, const Eigen::Vector3d& gyroBias) const;
  /// The IMU pose at which `points` (IMU frame) lie best on the planes of `map` (or of
  /// `planes`, as odometry.planes says), from `guess`: the odometry's update with a loose prior
  /// on the pose and nothing else. Directions the points do not fix stay at the guess.
  core::Pose3 registerTo(const VoxelMap& map, const PlaneMap& planes, const std::vector<Eigen::Vector3d>& points,
                         const core::Pose3& guess, UpdateReport& report) const;

 private:
  bool initialise(core::Stamp scanEnd);
  std::vector<Eigen::Vector3d> preprocess(const core::LidarScan& scan, std::vector<double>& times,
                                          std::vector<Eigen::Vector3d>& mapPoints, std::vector<double>& mapTimes) const;
  void trimImu();

  OdometryParams params_;
  core::Pose3 T_imu_lidar_, T_imu_base_;
  std::vector<core::ImuSample> imu_;
  LioState state_;
  bool initialised_ = false;
  bool static_start_ = true;
  bool have_map_ = false;
  VoxelMap map_;
  PlaneMap planes_;  ///< used when params.planes == "voxel"
  SkipCounts skipped_;
  std::vector<Eigen::Vector3d> last_points_;
  std::size_t scans_ = 0;
  // LiDAR-only mode: the last two poses for the constant-velocity prediction.
  core::Pose3 prev_pose_ = core::Pose3::Identity();
  core::Stamp prev_stamp_;
  bool have_prev_ = false;
};

}  // namespace adit::lio
