#pragma once
// The SLAM step: runs the LiDAR-inertial odometry over a log, closes loops over keyframes
// with a Ceres pose graph, and builds the 3D map from the optimised keyframes (runSlam).
// writeSlamOutputs then writes into the output folder
//   odometry.tum    poses of the base frame at every scan, odometry only
//   optimised.tum   the same after loop closure
//   map.pcd         the 3D map from the optimised keyframes (voxelised; z is the height)
//   scans.csv       per scan: time, processing ms, points, iterations, residual, degeneracy
//   slam.json       summary: topics, frames, extrinsics, skip counts, degenerate intervals,
//                   timing statistics, loops, peak memory

#include <string>
#include <vector>

#include "engine/core/point_cloud.hpp"
#include "engine/core/progress.hpp"
#include "engine/core/trajectory.hpp"
#include "engine/lio/lio_params.hpp"
#include "engine/lio/log_odometry.hpp"
#include "engine/lio/loop_closure.hpp"
#include "engine/lio/odometry.hpp"
#include "engine/lio/pose_graph.hpp"

namespace adit::lio {

struct SlamInput {
  std::string log;  ///< ROS1 bag
  SlamParams params;
};

/// One processed scan, as scans.csv lists it.
struct ScanRow {
  core::Stamp stamp;
  double time_ms = 0;
  std::size_t raw_points = 0, used_points = 0;
  UpdateReport update;
};

struct DegenerateInterval {
  core::Stamp start, end;
};

struct SlamResult {
  SlamInput input;
  std::string lidar_topic, imu_topic;
  std::string lidar_frame, imu_frame, base_frame;
  core::Trajectory odometry, optimised;
  core::PointCloud map;
  std::vector<ScanRow> scans;
  std::vector<DegenerateInterval> degenerate;
  SkipCounts skipped;
  std::size_t keyframes = 0, local_map_cells = 0;
  std::vector<LoopClosure> loops;
  std::vector<core::Stamp> loop_from, loop_to;  ///< the keyframes' stamps of each loop
  LoopSearchReport loop_search;
  PoseGraphReport graph;
  double peak_rss_mb = 0;
  bool static_start = true;  ///< false: the log started with the vehicle moving (no still window)
  /// What the odometry did to the start's poses (LogOdometry::run).
  LogOdometry::StartRevision start_revision;
  /// The filter's estimates at the last scan: gravity in the map frame [m/s^2] (not along -z
  /// when the start attitude was tilted), the IMU's biases.
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81), accel_bias = Eigen::Vector3d::Zero(),
                  gyro_bias = Eigen::Vector3d::Zero();

  std::size_t skippedScans() const { return skipped.before_init + skipped.time_backwards + skipped.too_few_points; }
  std::size_t degenerateScans() const;
  double medianMs() const;
  double p95Ms() const;
};

/// Throws core::Error for logs it cannot use (no LiDAR, IMU requested but absent, clocks
/// that do not overlap, missing extrinsics), naming the file and what is missing.
SlamResult runSlam(const SlamInput& in, core::Progress& progress);

/// Creates `outDir` and writes the files listed above (each atomically).
void writeSlamOutputs(const SlamResult& r, const std::string& outDir);

/// "slam: 643 scans (10 skipped), 84.1 m, ..." for a terminal.
std::string slamSummaryText(const SlamResult& r);

}  // namespace adit::lio
