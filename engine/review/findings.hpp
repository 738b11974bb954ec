#pragma once
// The automatic findings of a map review (the room-and-pillar paper's human consistency
// check starts from these): double walls, unknown holes inside free space, free space
// leaking behind a wall, isolated occupied speckle, and, when there is something to compare
// with, the grid against the 3D map's wall band at the 2D LiDARs' height and against the
// previous map version outside the region the update changed (per-tile Birk-Carpin omega).

#include <string>
#include <vector>

#include "engine/core/grid_map.hpp"
#include "engine/core/point_cloud.hpp"
#include "engine/review/finding.hpp"
#include "engine/review/review_params.hpp"

namespace adit::review {

struct ReviewInput {
  const core::GridMap* map = nullptr;
  /// The version this one follows, and the outlines of what its update changed (map frame).
  const core::GridMap* previous = nullptr;
  std::vector<std::vector<Eigen::Vector2d>> changed;
  /// The 3D map, its planar placement on the grid, and the 2D LiDARs' height in it.
  const core::PointCloud* cloud = nullptr;
  core::Pose2 cloud_to_map;
  double lidar_height = 0;
  ReviewParams params;
};

/// Every finding, numbered F001, F002, ... in the order above (all open).
std::vector<Finding> findFindings(const ReviewInput& in);

}  // namespace adit::review
