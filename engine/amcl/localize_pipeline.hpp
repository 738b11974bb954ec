#pragma once
// The localize step: replays a log's 2D LiDARs and wheel odometry through the Localizer on
// a map_server map (runLocalize); writeLocalizeOutputs writes into the output folder
//   poses.tum        the body's pose in the map frame at every scan
//   covariance.csv   per scan: pose, standard deviations, covariance, particles, scan agreement, state
//   events.json      initialisation, loading, delocalization / recovery, map disagreement, off-map
//   localize.json    summary: inputs, frames, counts, timing, statistics (histograms), accuracy
//   localize.md      the same for people
//   replay.bin       particles and scans at a decimated rate, for the studio's replay (replay_record.hpp)
// The body is the odometry's child frame (the LHD's rear body, which carries both 2D LiDARs).

#include <string>

#include "engine/amcl/amcl_params.hpp"
#include "engine/amcl/localize_stats.hpp"
#include "engine/amcl/localizer.hpp"
#include "engine/amcl/replay_record.hpp"
#include "engine/core/pose.hpp"
#include "engine/core/progress.hpp"
#include "engine/core/trajectory.hpp"

namespace adit::amcl {

struct LocalizeInput {
  std::string log;                ///< ROS1 bag
  std::string map;                ///< map_server YAML
  std::string initial_pose_from;  ///< TUM file or simulator run folder: the start pose at the first scan
  std::string truth;              ///< TUM file or simulator run folder: ground truth for the accuracy section
  AmclParams params;
};

struct LocalizeSummary {
  std::string body_frame, odom_topic;
  /// The beams' tilt: "imu /imu (front_body)", or "none: WHY" when they are taken flat.
  std::string tilt;
  std::size_t updates_flat = 0;  ///< tilt on, but an update outside the IMU's time took its beams flat
  std::size_t scans = 0, steps = 0, updates = 0, empty_scans = 0, scans_outside_odometry = 0, odometry_gaps = 0;
  double update_ms_median = 0, update_ms_p95 = 0;  ///< filter update wall time
  double replay_s = 0;                             ///< wall time of the replay (log reading included)
  double log_s = 0;                                ///< log duration
  std::size_t events = 0, delocalizations = 0, recoveries = 0;
  double clearance_share_above = 0;  ///< share of time the wall clearance is above the threshold
  double position_rmse = -1, heading_rmse_deg = -1, longest_error_episode = -1;  ///< -1 without truth
  std::string warning;                                                           ///< e.g. beams off the map
};

struct LocalizeResult {
  LocalizeInput input;
  LocalizeSummary summary;
  LocalizeAccuracy accuracy;
  std::vector<Histogram> histograms;
  std::vector<LocalizerEvent> events;
  LocalizerCounts counts;
  core::Stamp log_start;
  core::Trajectory poses;            ///< the body in the map frame at every scan
  std::vector<LocalizerStep> steps;  ///< the filter's state at each of those poses
  std::vector<ReplayFrame> replay;   ///< particles and scans at ReplayParams::rate_hz
};

/// Throws core::Error naming the file for unusable input (map, log topics, extrinsics,
/// an initial pose outside free space).
LocalizeResult runLocalize(const LocalizeInput& in, core::Progress& progress);

/// Creates `outDir` and writes the files listed above.
void writeLocalizeOutputs(const LocalizeResult& r, const std::string& outDir);

/// "localize (body rear_body): 3272 scans, ..." and the accuracy line when known.
std::string localizeSummaryText(const LocalizeResult& r);

}  // namespace adit::amcl
