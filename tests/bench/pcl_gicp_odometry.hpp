#pragma once
// The baseline the LIO benchmark runs beside Adit's odometry: scan-to-map odometry with
// PCL's own GICP (pcl::GeneralizedIterativeClosestPoint), constant-velocity initial
// guess, a local map of recent downsampled scans. PCL types stay inside the .cpp (its
// registration templates take long to compile: one translation unit only).

#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace adit::bench {

class PclGicpOdometry {
 public:
  explicit PclGicpOdometry(double voxel = 0.5, int mapScans = 20);
  ~PclGicpOdometry();
  /// Points in the sensor frame; returns the sensor pose in the world of the first scan.
  Eigen::Isometry3d add(const std::vector<Eigen::Vector3f>& points);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace adit::bench
