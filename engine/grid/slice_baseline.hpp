#pragma once
// Baseline (a) of the room-and-pillar paper: a horizontal slice of the 3D map at one
// height (the 2D LiDARs' height at the start of the drive). A cell is occupied when at
// least min_points points of the slice fall in it, free when the 3D map has points in its
// column but none in the slice (open ground seen from above or below), unknown otherwise.
// On a floor that rises by metres, the one slice cuts the floor up-slope and passes over
// the walls down-slope: the failure the paper shows.

#include "engine/core/grid_map.hpp"
#include "engine/core/point_cloud.hpp"
#include "engine/core/pose.hpp"
#include "engine/grid/grid_params.hpp"

namespace adit::grid {

/// `cloud` in the trajectory's frame; `A` is applied to it first (planar alignment);
/// `height` is the slice centre [m] in the cloud's frame.
core::GridMap sliceMap(const core::PointCloud& cloud, double height, const core::Pose2& A, const SliceParams& p,
                       double resolution);

}  // namespace adit::grid
