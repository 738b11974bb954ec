#pragma once
// The drone paper's tables for a correction run against ground truth: Table 1, the error at
// every distance marker ahead of the take-off with odometry only and after correction (both
// in the map frame, nothing fitted), and Table 2, each marker's true coordinates against
// where each trajectory puts it; plus the global APE (no alignment) of the odometry, the
// live output and the corrected trajectory. Written as accuracy.json and accuracy.md.

#include <optional>
#include <string>

#include "engine/correct/correct_run.hpp"
#include "engine/eval/marker_table.hpp"

namespace adit::correct {

struct TrajectoryError {
  double rmse = 0, max = 0;  ///< [m] position error against the truth, no alignment
};

struct MarkerAccuracy {
  std::string truth_name, markers_name;
  TrajectoryError odometry, live, corrected;
  std::optional<eval::MarkerTable> odometry_markers, corrected_markers;  ///< when the truth has markers
};

/// truth: a trajectory file or a simulator run folder (its markers are used); takeoff: the
/// take-off marker id, empty = the one nearest the truth's start. Throws core::Error naming
/// the truth when it does not overlap the run.
MarkerAccuracy evaluateCorrection(const CorrectionResult& run, const std::string& truth, const std::string& takeoff);

/// Writes dir/accuracy.json and dir/accuracy.md (atomically).
void writeAccuracy(const std::string& dir, const MarkerAccuracy& report);

/// The RMSE / max of each trajectory and the last marker, for a terminal.
std::string accuracySummaryText(const MarkerAccuracy& a);

}  // namespace adit::correct
