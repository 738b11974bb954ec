// `adit eval --ref REF --est EST --out DIR`: APE and RPE of an estimated trajectory
// against a reference (evo's definitions), and with distance markers the drone paper's
// accumulated-error tables; writes DIR/eval.json and DIR/eval.md and prints a summary.
// REF may be a simulator run folder (its ground truth and markers are used), EST an
// `adit slam` output folder (its optimised.tum, else odometry.tum).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <ostream>

#include "app/adit/commands.hpp"
#include "engine/eval/eval_report.hpp"
#include "engine/eval/reference_source.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/io/trajectory_file.hpp"

namespace adit::cli {
namespace {

struct EvalOptions {
  std::string ref, est, out, markers, takeoff, map, truth_cloud;
  eval::EvalParams params;
  std::string rpe_pairs = "reference";
  std::string marker_align = "origin";
  bool per_pose = false;
};

void run(const EvalOptions& o, Streams io) {
  const eval::ReferenceSource source = eval::resolveReference(o.ref);
  eval::EvalReport report;
  report.ref_name = source.trajectory;
  report.est_name = eval::resolveEstimate(o.est);
  report.params = o.params;
  report.params.rpe_pairs_from_reference = o.rpe_pairs == "reference";
  const core::Trajectory ref = io::readTrajectory(source.trajectory);
  const core::Trajectory est = io::readTrajectory(report.est_name);
  io.out << "reference " << report.ref_name << " (" << ref.size() << " poses), estimate " << report.est_name << " ("
         << est.size() << " poses)\n";
  report.metrics = eval::evaluateTrajectories(ref, est, report.params, report.ref_name, report.est_name);

  report.markers_name = o.markers.empty() ? source.markers : o.markers;
  if (!report.markers_name.empty()) {
    eval::MarkerTableParams mp;
    mp.origin_align = o.marker_align == "origin";
    mp.offset = o.params.association.offset;
    report.markers = eval::buildMarkerTable(ref, est, eval::readMarkers(report.markers_name), o.takeoff, mp,
                                            report.markers_name, report.est_name);
  } else if (!o.takeoff.empty()) {
    throw CLI::ValidationError("--takeoff", "needs markers: give --markers or a simulator run folder as --ref");
  }
  if (!o.map.empty()) {
    // The map is in the estimate's frame: the APE alignment brings it into the reference's.
    report.map_name = o.map;
    const bool runFolder = std::filesystem::is_directory(o.ref);
    if (o.truth_cloud.empty() && !runFolder)
      throw CLI::ValidationError("--truth-cloud", "needed with --map unless --ref is a simulator run folder");
    report.reference_cloud_name = !o.truth_cloud.empty() ? o.truth_cloud : o.ref + "/world_truth.pcd";
    report.map = eval::mapAccuracy(io::readPointCloud(o.map), io::readPointCloud(report.reference_cloud_name),
                                   report.metrics.alignment);
  }
  eval::ReportOptions ro;
  ro.per_pose = o.per_pose;
  eval::writeReports(o.out, report, ro);
  io.out << eval::reportSummary(report) << "reports in " << o.out << "/eval.json and " << o.out << "/eval.md\n";
}

}  // namespace

void addEvalCommand(CLI::App& app, Streams io) {
  auto* cmd = app.add_subcommand("eval", "Evaluate an estimated trajectory against a reference (APE, RPE, markers)");
  auto o = std::make_shared<EvalOptions>();
  cmd->add_option("--ref", o->ref, "Reference trajectory (.tum .txt .kitti) or a simulator run folder")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--est", o->est, "Estimated trajectory (.tum .txt .kitti) or an `adit slam` output folder")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--out", o->out, "Output folder for eval.json and eval.md")->required();
  cmd->add_option("--align", o->params.align, "Alignment of the estimate onto the reference for APE/RPE")
      ->check(CLI::IsMember({"se3", "sim3", "none", "origin"}))
      ->capture_default_str();
  cmd->add_option("--max-diff", o->params.association.max_diff, "Largest stamp difference of an associated pair [s]")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--offset", o->params.association.offset, "Added to the estimate's stamps before association [s]")
      ->capture_default_str();
  cmd->add_option("--rpe-delta", o->params.rpe_delta, "RPE pair spacing, in --rpe-unit")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--rpe-unit", o->params.rpe_unit, "Unit of --rpe-delta")
      ->check(CLI::IsMember({"frames", "m"}))
      ->capture_default_str();
  cmd->add_option("--rpe-pairs", o->rpe_pairs, "Metres of RPE pairs measured along the reference or the estimate")
      ->check(CLI::IsMember({"reference", "estimate"}))
      ->capture_default_str();
  cmd->add_option("--markers", o->markers,
                  "Distance markers: a simulation manifest.json or a CSV (id,distance_m,x,y,z)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--takeoff", o->takeoff,
                  "Marker the flight takes off at, e.g. M200 (default: the nearest to the "
                  "reference's start)");
  cmd->add_option("--marker-align", o->marker_align,
                  "Marker table: origin places the estimate's first pose on the reference; none takes it as it is")
      ->check(CLI::IsMember({"origin", "none"}))
      ->capture_default_str();
  cmd->add_flag("--per-pose", o->per_pose, "Also write the per-pose errors to eval.json");
  cmd->add_option("--map", o->map, "Also measure this 3D map (e.g. slam/map.pcd) against the true surface")
      ->check(CLI::ExistingFile);
  cmd->add_option("--truth-cloud", o->truth_cloud,
                  "True surface cloud for --map (default: the run folder's world_truth.pcd)")
      ->check(CLI::ExistingFile);
  cmd->callback([o, io] { run(*o, io); });
}

}  // namespace adit::cli
