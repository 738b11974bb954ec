#include "engine/correct/correct_report.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/core/atomic_file.hpp"
#include "engine/core/markdown_table.hpp"
#include "engine/core/report_header.hpp"
#include "engine/eval/evaluation.hpp"
#include "engine/eval/marker_file.hpp"
#include "engine/eval/reference_source.hpp"
#include "engine/io/trajectory_file.hpp"

namespace adit::correct {
namespace {

using Json = nlohmann::json;

TrajectoryError errorOf(const core::Trajectory& ref, const core::Trajectory& est, const std::string& refName,
                        const std::string& estName) {
  eval::EvalParams p;
  p.align = "none";
  const eval::TrajectoryMetrics m = eval::evaluateTrajectories(ref, est, p, refName, estName);
  return {m.ape_translation.stats.rmse, m.ape_translation.stats.max};
}

Json rowsJson(const eval::MarkerTable& t) {
  Json rows = Json::array();
  for (const auto& r : t.rows) {
    if (!r.reached || !r.estimated) continue;
    rows.push_back({{"id", r.id},
                    {"from_takeoff_m", r.from_takeoff_m},
                    {"along_m", r.along},
                    {"lateral_m", r.lateral},
                    {"vertical_m", r.vertical},
                    {"error_m", r.norm},
                    {"true_position", {r.marker_true.x(), r.marker_true.y(), r.marker_true.z()}},
                    {"estimated_position", {r.marker_estimated.x(), r.marker_estimated.y(), r.marker_estimated.z()}}});
  }
  return rows;
}

}  // namespace

MarkerAccuracy evaluateCorrection(const CorrectionResult& run, const std::string& truth, const std::string& takeoff) {
  MarkerAccuracy r;
  const eval::ReferenceSource src = eval::resolveReference(truth);
  r.truth_name = src.trajectory;
  r.markers_name = src.markers;
  const core::Trajectory ref = io::readTrajectory(src.trajectory);
  r.odometry = errorOf(ref, run.odometry, src.trajectory, "odometry.tum");
  r.live = errorOf(ref, run.live, src.trajectory, "live.tum");
  r.corrected = errorOf(ref, run.corrected, src.trajectory, "corrected.tum");
  if (!src.markers.empty()) {
    const auto markers = eval::readMarkers(src.markers);
    eval::MarkerTableParams mp;
    mp.origin_align = false;  // both are in the map frame: the errors are the global ones
    r.odometry_markers = eval::buildMarkerTable(ref, run.odometry, markers, takeoff, mp, src.markers, "odometry.tum");
    r.corrected_markers =
        eval::buildMarkerTable(ref, run.corrected, markers, takeoff, mp, src.markers, "corrected.tum");
  }
  return r;
}

void writeAccuracy(const std::string& dir, const MarkerAccuracy& a) {
  Json j = core::reportHeader("adit-correction-accuracy", 1);
  j["truth"] = a.truth_name;
  const auto err = [](const TrajectoryError& e) { return Json{{"rmse_m", e.rmse}, {"max_m", e.max}}; };
  j["position_error"] = {{"odometry", err(a.odometry)}, {"live", err(a.live)}, {"corrected", err(a.corrected)}};
  const auto f3 = [](double v) { return fmt::format("{:.3f}", v); };
  const auto s3 = [](double v) { return fmt::format("{:+.3f}", v); };
  core::MarkdownTable errors({{"trajectory"}, {"RMSE [m]"}, {"max [m]"}});
  errors.row({"odometry only (initial alignment)", f3(a.odometry.rmse), f3(a.odometry.max)})
      .row({"live output", f3(a.live.rmse), f3(a.live.max)})
      .row({"corrected (re-composed)", f3(a.corrected.rmse), f3(a.corrected.max)});
  std::ostringstream md;
  md << "# Prior-map correction against the ground truth\n\nTruth `" << a.truth_name
     << "`. Position errors in the map frame, nothing fitted.\n\n"
     << errors.str();
  if (a.odometry_markers && a.corrected_markers) {
    const eval::MarkerTable &o = *a.odometry_markers, &c = *a.corrected_markers;
    j["markers"] = {
        {"file", a.markers_name}, {"takeoff", o.takeoff_id}, {"odometry", rowsJson(o)}, {"corrected", rowsJson(c)}};
    core::MarkdownTable table1({{"marker"},
                                {"from take-off [m]"},
                                {"odometry: along"},
                                {"lateral"},
                                {"vertical"},
                                {"3D [m]"},
                                {"corrected: along"},
                                {"lateral"},
                                {"vertical"},
                                {"3D [m]"}});
    core::MarkdownTable table2(
        {{"marker"}, {"true x"}, {"y"}, {"z"}, {"odometry x"}, {"y"}, {"z"}, {"corrected x"}, {"y"}, {"z"}});
    for (std::size_t i = 0; i < o.rows.size() && i < c.rows.size(); ++i) {
      const eval::MarkerRow &ro = o.rows[i], &rc = c.rows[i];
      if (!ro.reached || !ro.estimated || !rc.estimated) continue;
      std::vector<std::string> r1 = {ro.id, fmt::format("{:.0f}", ro.from_takeoff_m)};
      for (const eval::MarkerRow* r : {&ro, &rc})
        for (const std::string& cell : {s3(r->along), s3(r->lateral), s3(r->vertical), f3(r->norm)}) r1.push_back(cell);
      table1.row(std::move(r1));
      std::vector<std::string> r2 = {ro.id};
      for (const Eigen::Vector3d* v : {&ro.marker_true, &ro.marker_estimated, &rc.marker_estimated})
        for (int k = 0; k < 3; ++k) r2.push_back(f3((*v)(k)));
      table2.row(std::move(r2));
    }
    md << "\n## Table 1: error at each marker, take-off at " << o.takeoff_id << "\n\n"
       << table1.str() << "\n## Table 2: marker coordinates [m]\n\n"
       << table2.str();
  }
  core::writeFileAtomic(dir + "/accuracy.json", j.dump(2) + "\n");
  core::writeFileAtomic(dir + "/accuracy.md", md.str());
}

std::string accuracySummaryText(const MarkerAccuracy& a) {
  std::string out = fmt::format(
      "position error (RMSE / max, no alignment): odometry only {:.3f} / {:.3f} m, live {:.3f} / {:.3f} m, corrected "
      "{:.3f} / {:.3f} m\n",
      a.odometry.rmse, a.odometry.max, a.live.rmse, a.live.max, a.corrected.rmse, a.corrected.max);
  if (a.corrected_markers)
    if (const eval::MarkerRow* last = a.corrected_markers->last()) {
      const eval::MarkerRow* odo = a.odometry_markers->last();
      out += fmt::format("at the last marker {}: odometry only {:.3f} m, corrected {:.3f} m\n", last->id,
                         odo ? odo->norm : 0.0, last->norm);
    }
  return out;
}

}  // namespace adit::correct
