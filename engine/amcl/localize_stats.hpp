#pragma once
// The statistics the room-and-pillar paper plots for its missions: histograms over time of
// the vehicle's speed, of the estimate's position and heading standard deviations, and of
// the wall clearance measured by the 2D LiDARs (the share of time above 0.6 m is the
// paper's headline); and, with ground truth, the localization error.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "engine/core/pose.hpp"
#include "engine/core/stamp.hpp"
#include "engine/core/trajectory.hpp"

namespace adit::amcl {

struct Histogram {
  std::string quantity, unit;
  double lo = 0, width = 1;
  std::vector<double> seconds;  ///< time spent in each bin [s]
  double above = 0;             ///< [s] beyond the last bin
  Histogram(std::string q, std::string u, double lo, double width, int bins);
  void add(double value, double dt);
  double total() const;
  /// Share of the time with a value above `v` (bins split linearly).
  double shareAbove(double v) const;
  nlohmann::json toJson() const;
};

struct ErrorEpisode {
  double start = 0, end = 0;  ///< [s] since the log start: error above the threshold
  double peak = 0;            ///< [m]
};

struct LocalizeAccuracy {
  bool available = false;
  std::string truth;
  std::size_t poses = 0;
  double position_rmse = 0, heading_rmse_deg = 0, position_max = 0, position_p95 = 0;
  /// The same outside the episodes (while localized: what a kidnapping does not spoil).
  double tracking_position_rmse = 0, tracking_heading_rmse_deg = 0;
  double lost_threshold = 0.5;         ///< [m] error that counts as delocalized
  std::vector<ErrorEpisode> episodes;  ///< intervals with error above lost_threshold
  double longest_episode = 0;          ///< [s]
  nlohmann::json toJson() const;
};

/// Errors of `poses` (body in the map frame) against `truth` (same body, same frame).
/// Poses outside the truth's span are left out.
LocalizeAccuracy measureAccuracy(const std::vector<core::StampedPose>& poses, const core::Trajectory& truth,
                                 core::Stamp logStart, double lostThreshold);

/// Wall clearance of a scan: the smallest lateral gap between the body's footprint (x in
/// [xMin, xMax], |y| <= halfWidth) and the returns beside it; negative values are hits
/// inside the footprint (noise or the vehicle itself) and are ignored. -1 when no return
/// lies beside the body.
double wallClearance(const std::vector<Eigen::Vector2d>& bodyPoints, double xMin, double xMax, double halfWidth);

}  // namespace adit::amcl
