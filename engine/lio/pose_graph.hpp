#pragma once
// A pose graph over keyframes, optimised with Ceres: odometry edges between consecutive
// keyframes and loop edges (with a robust Cauchy loss, so that one bad loop cannot bend
// the whole map). The first keyframe is held fixed.

#include <vector>

#include "engine/core/pose.hpp"

namespace adit::lio {

struct PoseEdge {
  std::size_t from = 0, to = 0;
  core::Pose3 relative = core::Pose3::Identity();  ///< T_from^-1 T_to as measured
  double sigma_translation = 0.05;                 ///< [m]
  double sigma_rotation = 0.005;                   ///< [rad]
  bool robust = false;
};

struct PoseGraphReport {
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;
  bool converged = false;
};

/// Optimises `poses` in place.
PoseGraphReport optimisePoseGraph(std::vector<core::Pose3>& poses, const std::vector<PoseEdge>& edges);

}  // namespace adit::lio
