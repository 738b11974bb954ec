#pragma once
// The beams of one filter update, in the body frame at the update's time. Each laser's
// scan contributes up to max_beams beams chosen evenly among its *valid* beams (finite,
// not closer than its minimum range, and for the likelihood field shorter than
// max_range): choosing first and dropping invalid ones after (what ROS AMCL does) can leave
// a handful of beams when much of a scan is out of range. Every beam is deskewed: the
// body's pose at the beam's own time, from odometry, relative to the update time.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "engine/core/pose.hpp"
#include "engine/core/sensor_data.hpp"

namespace adit::amcl {

struct LaserParams;

struct BeamSet {
  std::vector<Eigen::Vector2d> ends;     ///< [m] end points in the body frame
  std::vector<Eigen::Vector2d> origins;  ///< [m] sensor position at the beam, body frame
  std::vector<double> angles;            ///< [rad] beam direction in the body frame
  std::vector<double> ranges;            ///< [m] measured range (max_range for no return)
  std::vector<bool> max_reading;         ///< no return within max_range (beam model only)
  void clear();
  std::size_t size() const { return ends.size(); }
};

struct BeamCounts {
  std::size_t scans = 0;
  std::size_t empty_scans = 0;  ///< scans with no valid beam (skipped)
  std::size_t valid = 0, invalid = 0, used = 0;
};

/// Appends the chosen beams of `scan`. `first` / `last`: body poses (relative to the
/// update's body pose) at the scan's first and last beam; `mount`: body <- laser. With
/// `withMaxReadings` (beam model), beams without a return count as valid max readings.
void addScanBeams(const core::LaserScan2D& scan, const core::Pose2& mount, const core::Pose2& first,
                  const core::Pose2& last, const LaserParams& p, bool withMaxReadings, BeamSet& out,
                  BeamCounts& counts);

/// The same, each beam through the body's tilt: `tilt` is the body's roll and pitch (its
/// rotation with the yaw taken out) and `mount3` the laser's full mount, so a beam's origin
/// and end are where the tilted laser put them, projected onto the map plane.
void addScanBeams(const core::LaserScan2D& scan, const core::Pose3& mount3, const Eigen::Matrix3d& tilt,
                  const core::Pose2& first, const core::Pose2& last, const LaserParams& p, bool withMaxReadings,
                  BeamSet& out, BeamCounts& counts);

}  // namespace adit::amcl
