#pragma once
// Internal to engine/review: one function per kind of finding (findings.cpp runs them).

#include <vector>

#include "engine/core/point_cloud.hpp"
#include "engine/review/cell_masks.hpp"

namespace adit::review {

/// The 3D map, placed on the grid, and the 2D LiDARs' height in it.
struct WallBand {
  const core::PointCloud* cloud = nullptr;
  core::Pose2 cloud_to_map;
  double height = 0;  ///< [m] in the cloud's frame
};

std::vector<Finding> findSpeckle(const core::GridMap& map, const CellMasks& m, const ReviewParams& p);
std::vector<Finding> findUnknownHoles(const core::GridMap& map, const CellMasks& m, const ReviewParams& p);
std::vector<Finding> findSeeThrough(const core::GridMap& map, const CellMasks& m, const ReviewParams& p);
std::vector<Finding> findDoubleWalls(const core::GridMap& map, const CellMasks& m, const ReviewParams& p);
/// `excluded`: the cells an update changed (and a margin), where older maps say nothing.
std::vector<Finding> findMismatch3d(const core::GridMap& map, const CellMasks& m, const WallBand& band,
                                    const cv::Mat& excluded, const ReviewParams& p);
std::vector<Finding> findVersionDisagreement(const core::GridMap& map, const CellMasks& m,
                                             const core::GridMap& previous, const cv::Mat& excluded,
                                             const ReviewParams& p);

}  // namespace adit::review
