#pragma once
// The correct step: the drone paper's Algorithm 1 over a log. The LiDAR-inertial odometry
// gives a pose per scan; every pose goes out as T_GM * T_lio at the odometry rate. Every
// 1 / rate_hz seconds of log time a scan is registered to the global map on a worker thread
// and its result updates T_GM from that scan's time on (runCorrection).
// writeCorrectionOutputs writes to the output folder:
//   corrected.tum     every odometry pose re-composed with the corrections (map frame)
//   live.tum          the poses as they went out, each with the T_GM known at that moment
//   odometry.tum      odometry only: the initial alignment, never corrected (map frame)
//   corrections.json  the initial alignment, every correction (time, delta, residuals,
//                     accepted or the test it failed and why), counts, timing, rates

#include <string>
#include <vector>

#include "engine/core/progress.hpp"
#include "engine/core/trajectory.hpp"
#include "engine/correct/initial_alignment.hpp"

namespace adit::correct {

struct CorrectionEvent {
  std::size_t scan = 0;
  core::Stamp stamp;       ///< the scan's time: the correction holds from here on
  core::Stamp applied_at;  ///< the scan time at which the result landed in the live output
  double compute_ms = 0;
  RegistrationResult result;
  bool confirmed = false;  ///< refused for its size alone, then taken because the next one agreed
  /// How the correction moved the vehicle's pose at the scan: translation difference (map
  /// frame) and rotation new * old^-1; identity when rejected.
  core::Pose3 delta = core::Pose3::Identity();
};

struct CorrectionResult {
  core::Trajectory odometry, live, corrected;  ///< base frame, map frame
  InitialAlignment initial;
  std::vector<CorrectionEvent> events;
  std::size_t accepted = 0, rejected = 0;
  MapIndexStats map;
  double map_load_s = 0;
  std::string map_cache;  ///< what happened to the index cache (see LoadedMapIndex::cache)
  std::string base_frame;
};

struct CorrectInput {
  std::string log;  ///< ROS1 bag
  std::string map;  ///< the global (survey) map, .pcd or .ply
  CorrectParams params;
  InitialGuess guess;
};

/// Throws core::Error naming the file for a log or map it cannot use, and naming the map for
/// a start it cannot find (see alignInitial).
CorrectionResult runCorrection(const CorrectInput& in, core::Progress& progress);

/// Creates `outDir` and writes corrected.tum, live.tum, odometry.tum and corrections.json.
void writeCorrectionOutputs(const CorrectionResult& r, const CorrectInput& in, const std::string& outDir);

/// The map, the start and the correction counts, for a terminal.
std::string correctionSummaryText(const CorrectionResult& r);

/// The start as the user gave it: a pose "x,y,z,yaw_deg", a marker id (its coordinates from
/// `markers`, a manifest.json or CSV, or else from the truth run folder's manifest), or
/// neither (search). Throws core::Error naming what is wrong.
InitialGuess initialGuessOf(const std::string& pose, const std::string& marker, const std::string& markers,
                            const std::string& truth);

}  // namespace adit::correct
