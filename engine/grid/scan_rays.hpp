#pragma once
// A planar laser scan as rays in the map plane: each beam gets its own sensor pose,
// interpolated between the poses at the first and the last beam (the scan's sweep), and
// becomes an origin, an end point and whether the end is a return (mark) or only the
// limit of free space (a max-range beam: clear, mark nothing). NaN / -Inf ranges and
// returns closer than the minimum range are skipped and counted. With near-field
// thinning, a ray's origin moves out along the beam to where its neighbours thin out
// (each cell near the sensor is still crossed by some beam; see scan_rays.cpp).

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "engine/core/pose.hpp"
#include "engine/core/sensor_data.hpp"
#include "engine/grid/grid_params.hpp"

namespace adit::grid {

struct Ray {
  Eigen::Vector2d origin, end;  ///< [m] in the map frame
  bool hit = true;              ///< false: nothing returned within range (clear only)
};

struct BeamCounts {
  std::size_t scans = 0;
  std::size_t hits = 0;        ///< returns marked
  std::size_t max_range = 0;   ///< +Inf or beyond max_range: cleared only
  std::size_t non_finite = 0;  ///< NaN / -Inf: skipped
  std::size_t too_close = 0;   ///< closer than the minimum range: skipped
  BeamCounts& operator+=(const BeamCounts& o);
};

/// Time of the scan's last beam.
core::Stamp scanEnd(const core::LaserScan2D& scan);

/// Flattened: poses in the plane (the paper's method).
void scanRays(const core::LaserScan2D& scan, const core::Pose2& first, const core::Pose2& last, const MappingParams& p,
              std::vector<Ray>& rays, BeamCounts& counts);
/// Tilted: each beam in the laser's 3D plane, projected to the map plane (end point's x, y).
void scanRays(const core::LaserScan2D& scan, const core::Pose3& first, const core::Pose3& last, const MappingParams& p,
              std::vector<Ray>& rays, BeamCounts& counts);

}  // namespace adit::grid
