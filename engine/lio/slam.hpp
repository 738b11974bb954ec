#pragma once
// `adit slam`: runs the LiDAR-inertial odometry over a log, closes loops over keyframes
// with a Ceres pose graph, and writes
//   odometry.tum    poses of the base frame at every scan, odometry only
//   optimised.tum   the same after loop closure
//   map.pcd         the 3D map from the optimised keyframes (voxelised; z is the height)
//   scans.csv       per scan: time, processing ms, points, iterations, residual, degeneracy
//   slam.json       summary: topics, frames, extrinsics, skip counts, degenerate intervals,
//                   timing statistics, loops, peak memory

#include <string>
#include <vector>

#include "engine/core/progress.hpp"
#include "engine/core/trajectory.hpp"
#include "engine/lio/lio_params.hpp"

namespace adit::lio {

struct SlamSummary {
  std::size_t scans = 0, skipped = 0;
  double median_ms = 0, p95_ms = 0;
  std::size_t keyframes = 0, loops = 0;
  std::size_t degenerate_scans = 0;
  double peak_rss_mb = 0;
  double length_m = 0;
  core::Trajectory odometry, optimised;
};

/// Throws core::Error for logs it cannot use (no LiDAR, IMU requested but absent, clocks
/// that do not overlap, missing extrinsics), naming the file and what is missing.
SlamSummary runSlam(const std::string& logPath, const SlamParams& params, const std::string& outDir,
                    core::Progress& progress);

}  // namespace adit::lio
