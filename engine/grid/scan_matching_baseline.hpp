#pragma once
// Baseline (b) of the room-and-pillar paper: pure 2D SLAM from the 2D LiDARs and wheel
// odometry, no 3D data. Each time the odometry has moved update_distance or
// update_angle, the newest scan of each laser is matched against the grid built so far
// (correlative_matcher) starting from the odometry prediction, and inserted at the
// matched pose. The result is the trajectory of the odometry's body frame (the
// corrections interpolated between matches) for the common rendering pass.

#include <string>
#include <vector>

#include "engine/core/progress.hpp"
#include "engine/core/trajectory.hpp"
#include "engine/grid/grid_params.hpp"

namespace adit::io {
class LogReader;
}

namespace adit::grid {

struct ScanMatchingResult {
  core::Trajectory body;  ///< the odometry's child frame in the matcher's map frame (z = 0)
  std::string body_frame;
  std::string odom_topic;
  std::size_t matches = 0, unmatched = 0;
  double mean_score = 0;
};

/// Throws core::Error naming the log when it has no usable odometry topic or the lasers'
/// frames are not connected to the odometry's body frame in /tf_static.
ScanMatchingResult runScanMatching(const io::LogReader& log, const std::vector<std::string>& laserTopics,
                                   const MappingParams& mapping, const MatchingParams& p, core::Progress& progress);

}  // namespace adit::grid
