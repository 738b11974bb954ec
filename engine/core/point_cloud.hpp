#pragma once
// A plain 3D point cloud: positions plus an optional per-point intensity. This is the
// engine's map/cloud type; PCL types appear only inside engine/io's PCD/PLY code.

#include <Eigen/Core>
#include <vector>

namespace adit::core {

struct PointCloud {
  std::vector<Eigen::Vector3f> points;  ///< [m]
  std::vector<float> intensity;         ///< empty or points.size()

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool hasIntensity() const { return !intensity.empty(); }
};

}  // namespace adit::core
