#pragma once
// Level of detail for large point clouds: a voxel-grid decimation that keeps the first
// point met in each occupied voxel, with the voxel size chosen so that about `target`
// points remain. The 3D view shows the decimated overview while the camera moves and the
// full cloud when it is still. Plain C++ (Eigen), no Qt or VTK.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/core/progress.hpp"

namespace adit::widgets {

struct Decimation {
  std::vector<std::uint32_t> indices;  ///< into the input, ascending
  double voxel = 0;                    ///< [m] edge of the voxels used
};

/// One point per voxel of edge `voxel` [m] (> 0).
std::vector<std::uint32_t> voxelDecimate(const std::vector<Eigen::Vector3f>& points, double voxel,
                                         const std::vector<std::uint32_t>* subset = nullptr,
                                         core::Progress* progress = nullptr);

/// Picks the voxel size so that between about target / 4 and 1.3 target points remain
/// (fewer only when the cloud itself has fewer points: then every point is kept).
Decimation decimateToTarget(const std::vector<Eigen::Vector3f>& points, std::size_t target,
                            core::Progress* progress = nullptr);

}  // namespace adit::widgets
