#pragma once
// Reports of a trajectory evaluation: JSON for machines (every statistic, the alignment,
// the marker tables, optionally the per-pose errors), Markdown tables for people, and a
// few summary lines for a terminal. Files are written atomically.

#include <optional>
#include <string>

#include "engine/eval/evaluation.hpp"
#include "engine/eval/map_accuracy.hpp"
#include "engine/eval/marker_table.hpp"

namespace adit::eval {

struct EvalReport {
  std::string ref_name, est_name, markers_name;  ///< the input files
  EvalParams params;
  TrajectoryMetrics metrics;
  std::optional<MarkerTable> markers;
  std::string map_name, reference_cloud_name;  ///< with `map`
  std::optional<MapAccuracy> map;              ///< the 3D map against the true surface
};

struct ReportOptions {
  bool per_pose = false;  ///< JSON: also the stamps and per-pose / per-pair errors
};

std::string reportJson(const EvalReport& r, const ReportOptions& options = {});
std::string reportMarkdown(const EvalReport& r);
/// APE / RPE rmse and friends, and the accumulated marker error, one line each.
std::string reportSummary(const EvalReport& r);

/// Creates `dir` if needed and writes dir/eval.json and dir/eval.md (atomically). Throws
/// core::Error naming the folder or file on failure.
void writeReports(const std::string& dir, const EvalReport& r, const ReportOptions& options = {});

}  // namespace adit::eval
