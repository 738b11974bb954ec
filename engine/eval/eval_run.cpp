#include "engine/eval/eval_run.hpp"

#include <filesystem>

#include "engine/core/error.hpp"
#include "engine/eval/marker_file.hpp"
#include "engine/eval/reference_source.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/io/trajectory_file.hpp"

namespace adit::eval {

EvalReport runEval(const EvalInput& in) {
  const ReferenceSource source = resolveReference(in.ref);
  EvalReport report;
  report.ref_name = source.trajectory;
  report.est_name = resolveEstimate(in.est);
  report.params = in.params.eval;
  const core::Trajectory ref = io::readTrajectory(source.trajectory);
  const core::Trajectory est = io::readTrajectory(report.est_name);
  report.metrics = evaluateTrajectories(ref, est, report.params, report.ref_name, report.est_name);

  report.markers_name = in.markers.empty() ? source.markers : in.markers;
  if (!report.markers_name.empty()) {
    MarkerTableParams mp;
    mp.origin_align = in.params.marker_align == "origin";
    mp.offset = in.params.eval.association.offset;
    report.markers = buildMarkerTable(ref, est, readMarkers(report.markers_name), in.takeoff, mp, report.markers_name,
                                      report.est_name);
  } else if (!in.takeoff.empty()) {
    throw core::Error("", "input 'takeoff'",
                      "needs markers: give the markers or a simulator run folder as the reference");
  }
  if (!in.map.empty()) {
    // The map is in the estimate's frame: the APE alignment brings it into the reference's.
    report.map_name = in.map;
    const bool runFolder = std::filesystem::is_directory(in.ref);
    if (in.truth_cloud.empty() && !runFolder)
      throw core::Error(in.map, "",
                        "needs the true surface (truth-cloud) unless the reference is a simulator run folder");
    report.reference_cloud_name = !in.truth_cloud.empty() ? in.truth_cloud : in.ref + "/world_truth.pcd";
    report.map = mapAccuracy(io::readPointCloud(in.map), io::readPointCloud(report.reference_cloud_name),
                             report.metrics.alignment);
  }
  return report;
}

std::string evalSummaryText(const EvalReport& r) {
  return "reference " + r.ref_name + " (" + std::to_string(r.metrics.ref_poses) + " poses), estimate " + r.est_name +
         " (" + std::to_string(r.metrics.est_poses) + " poses)\n" + reportSummary(r);
}

}  // namespace adit::eval
