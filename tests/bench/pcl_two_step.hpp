#pragma once
// The baseline the correction benchmark runs beside Adit's registration: the drone paper's
// two-step correction as PCL users build it. The map is cropped to 100 m around the
// prediction; coarse: VoxelGrid 1 m on scan and map, pcl::IterativeClosestPoint (2 m
// correspondences); fine: VoxelGrid 0.3 m, then ICP, GICP (1 m correspondences) or NDT
// (1 m cells). PCL types stay inside the .cpp (one translation unit for its templates).

#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace adit::bench {

enum class PclFine { Icp, Gicp, Ndt };

class PclTwoStep {
 public:
  PclTwoStep(const std::vector<Eigen::Vector3f>& map, PclFine fine);
  ~PclTwoStep();
  /// scan: body frame; prediction: map <- body. Returns the refined map <- body.
  Eigen::Isometry3d correct(const std::vector<Eigen::Vector3d>& scan, const Eigen::Isometry3d& prediction) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace adit::bench
