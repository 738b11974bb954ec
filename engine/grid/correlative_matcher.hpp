#pragma once
// Real-time correlative scan matching (Olson 2009), two resolutions: the likelihood field
// of the map's occupied cells (exp(-d^2 / 2 sigma^2), d from a distance transform) over a
// window around the prediction, and a coarse copy max-pooled over coarse_resolution so
// that a coarse score bounds the fine scores below it. For every rotation in the window
// the coarse level picks the best translation, the fine level searches the cells under it;
// the best (x, y, yaw) by mean likelihood minus a small odometry prior wins.

#include <Eigen/Core>
#include <vector>

#include "engine/core/pose.hpp"
#include "engine/grid/grid_params.hpp"
#include "engine/grid/occupancy_mapper.hpp"

namespace adit::grid {

struct MatchResult {
  core::Pose2 pose;      ///< best pose of the body
  double score = 0;      ///< mean likelihood of the points at that pose (0..1)
  bool matched = false;  ///< false: too few map cells or points; pose = the prediction
};

/// `points`: the scan's end points in the body frame [m]; `predicted`: the body's pose from
/// odometry in the map frame.
MatchResult matchScan(const OccupancyMapper& map, const std::vector<Eigen::Vector2d>& points,
                      const core::Pose2& predicted, const MatchingParams& p);

}  // namespace adit::grid
