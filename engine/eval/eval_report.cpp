#include "engine/eval/eval_report.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/markdown_table.hpp"
#include "engine/core/report_header.hpp"

namespace adit::eval {
namespace {

using nlohmann::json;

json statsJson(const MetricResult& m, const char* unit) {
  const Statistics& s = m.stats;
  return {{"unit", unit}, {"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median}, {"std", s.std},
          {"min", s.min}, {"max", s.max},   {"sse", s.sse},   {"count", s.count}};
}

json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// APE / RPE statistics as a table, one row per relation.
struct StatsTable {
  core::MarkdownTable table{{{"relation"},
                             {"unit"},
                             {"rmse", core::MarkdownTable::Right},
                             {"mean", core::MarkdownTable::Right},
                             {"median", core::MarkdownTable::Right},
                             {"std", core::MarkdownTable::Right},
                             {"min", core::MarkdownTable::Right},
                             {"max", core::MarkdownTable::Right},
                             {"count", core::MarkdownTable::Right}}};
  StatsTable& row(const char* name, const char* unit, const Statistics& s) {
    std::vector<std::string> cells = {name, *unit ? unit : "-"};
    for (double v : {s.rmse, s.mean, s.median, s.std, s.min, s.max}) cells.push_back(fmt::format("{:.6f}", v));
    cells.push_back(std::to_string(s.count));
    table.row(std::move(cells));
    return *this;
  }
};

std::string rpeDeltaText(const EvalParams& p) {
  std::ostringstream o;
  o << p.rpe_delta << " " << (p.rpe_unit == "m" ? "m" : "frames");
  if (p.rpe_unit == "m") o << " along the " << (p.rpe_pairs_from_reference ? "reference" : "aligned estimate");
  return o.str();
}

std::string mapLine(const MapAccuracy& a) {
  return fmt::format(
      "3D map against the true surface: mean {:.4f} m, median {:.4f} m, p95 {:.4f} m, {:.1f} % within 0.10 m ({} "
      "points)\n",
      a.distance.mean, a.distance.median, a.p95, 100.0 * a.within_10cm, a.map_points);
}
}  // namespace

std::string reportJson(const EvalReport& r, const ReportOptions& options) {
  const TrajectoryMetrics& m = r.metrics;
  json j = core::reportHeader("adit-eval", 1);
  j["reference"] = {{"file", r.ref_name}, {"poses", m.ref_poses}};
  j["estimate"] = {{"file", r.est_name}, {"poses", m.est_poses}};
  j["association"] = {{"max_diff_s", r.params.association.max_diff},
                      {"offset_s", r.params.association.offset},
                      {"pairs", m.association.size()},
                      {"span_s", {m.stamps.front().seconds(), m.stamps.back().seconds()}},
                      {"reference_length_m", m.ref_length_m}};
  json R = json::array();
  for (int i = 0; i < 3; ++i) R.push_back(vec(m.alignment.rotation.row(i).transpose()));
  j["alignment"] = {{"mode", toString(m.align_mode)},
                    {"rotation", R},
                    {"translation", vec(m.alignment.translation)},
                    {"scale", m.alignment.scale}};
  j["ape"] = {{"translation_part", statsJson(m.ape_translation, "m")},
              {"rotation_angle", statsJson(m.ape_rotation, "deg")},
              {"full_transformation", statsJson(m.ape_full, "")}};
  j["rpe"] = {{"delta", r.params.rpe_delta},
              {"delta_unit", r.params.rpe_unit},
              {"pairs_from", r.params.rpe_pairs_from_reference ? "reference" : "estimate"},
              {"pairs", m.rpe_pairs.size()},
              {"translation_part", statsJson(m.rpe_translation, "m")},
              {"rotation_angle", statsJson(m.rpe_rotation, "deg")}};
  if (r.markers) {
    const MarkerTable& t = *r.markers;
    json rows = json::array();
    for (const auto& row : t.rows) {
      json o = {{"id", row.id},           {"distance_m", row.distance_m}, {"from_takeoff_m", row.from_takeoff_m},
                {"reached", row.reached}, {"estimated", row.estimated},   {"true_position", vec(row.marker_true)}};
      if (row.reached) {
        o["pass_time"] = row.pass_time.seconds();
        o["pass_offset_m"] = row.pass_offset_m;
      }
      if (row.estimated) {
        o["along_m"] = row.along;
        o["lateral_m"] = row.lateral;
        o["vertical_m"] = row.vertical;
        o["norm_m"] = row.norm;
        o["estimated_position"] = vec(row.marker_estimated);
        o["marker_error_m"] = (row.marker_estimated - row.marker_true).norm();
      }
      rows.push_back(o);
    }
    j["markers"] = {{"file", r.markers_name},
                    {"takeoff", t.takeoff_id},
                    {"takeoff_distance_m", t.takeoff_distance_m},
                    {"takeoff_offset_m", t.takeoff_offset_m},
                    {"origin_aligned", t.origin_aligned},
                    {"rows", rows},
                    {"accumulated", nullptr}};
    if (const MarkerRow* last = t.last())
      j["markers"]["accumulated"] = {{"id", last->id},
                                     {"from_takeoff_m", last->from_takeoff_m},
                                     {"along_m", last->along},
                                     {"lateral_m", last->lateral},
                                     {"vertical_m", last->vertical},
                                     {"norm_m", last->norm}};
  }
  if (r.map) {
    const MapAccuracy& a = *r.map;
    j["map_accuracy"] = {{"map", r.map_name},
                         {"reference_cloud", r.reference_cloud_name},
                         {"map_points", a.map_points},
                         {"reference_points", a.reference_points},
                         {"cap_m", a.max_distance},
                         {"mean_m", a.distance.mean},
                         {"median_m", a.distance.median},
                         {"rmse_m", a.distance.rmse},
                         {"p95_m", a.p95},
                         {"max_m", a.distance.max},
                         {"within_10cm", a.within_10cm}};
  }
  if (options.per_pose) {
    json stamps = json::array();
    for (const auto& s : m.stamps) stamps.push_back(s.seconds());
    json pairs = json::array();
    for (const auto& [a, b] : m.rpe_pairs) pairs.push_back({a, b});
    j["per_pose"] = {{"stamps", stamps},
                     {"ape_translation_m", m.ape_translation.errors},
                     {"ape_rotation_deg", m.ape_rotation.errors},
                     {"rpe_pairs", pairs},
                     {"rpe_translation_m", m.rpe_translation.errors},
                     {"rpe_rotation_deg", m.rpe_rotation.errors}};
  }
  return j.dump(2) + "\n";
}

std::string reportMarkdown(const EvalReport& r) {
  const TrajectoryMetrics& m = r.metrics;
  std::ostringstream o;
  o << "# Trajectory evaluation\n\n"
    << "* reference: `" << r.ref_name << "` (" << m.ref_poses << " poses)\n"
    << "* estimate: `" << r.est_name << "` (" << m.est_poses << " poses)\n"
    << "* associated: " << m.association.size() << " pairs within " << r.params.association.max_diff << " s"
    << (r.params.association.offset != 0
            ? " (estimate offset " + fmt::format("{:g}", r.params.association.offset) + " s)"
            : "")
    << ", " << fmt::format("{:.2f}", m.stamps.back().seconds() - m.stamps.front().seconds()) << " s, "
    << fmt::format("{:.2f}", m.ref_length_m) << " m of reference path\n"
    << "* alignment: " << toString(m.align_mode);
  if (m.align_mode == AlignMode::Sim3) o << " (scale " << fmt::format("{:.6f}", m.alignment.scale) << ")";
  o << "\n\n## APE\n\n"
    << StatsTable()
           .row("translation part", "m", m.ape_translation.stats)
           .row("rotation angle", "deg", m.ape_rotation.stats)
           .row("full transformation", "", m.ape_full.stats)
           .table.str();
  o << "\n## RPE (delta " << rpeDeltaText(r.params) << ", " << m.rpe_pairs.size() << " pairs)\n\n"
    << StatsTable()
           .row("translation part", "m", m.rpe_translation.stats)
           .row("rotation angle", "deg", m.rpe_rotation.stats)
           .table.str();

  if (r.markers) {
    const MarkerTable& t = *r.markers;
    o << "\n## Distance markers: take-off at " << t.takeoff_id << " (" << fmt::format("{:g}", t.takeoff_distance_m)
      << " m)\n\n"
      << "Markers from `" << r.markers_name << "`. The estimate is "
      << (t.origin_aligned ? "placed on the reference at its first pose" : "taken as it is, in the reference's frame")
      << ", not fitted: errors are the drift accumulated since take-off. Along is positive when the estimate is "
         "ahead in the direction of travel, lateral when it is to the left.\n\n";
    const auto R = core::MarkdownTable::Right;
    core::MarkdownTable errors({{"marker"},
                                {"from take-off [m]", R},
                                {"along [m]", R},
                                {"lateral [m]", R},
                                {"vertical [m]", R},
                                {"3D [m]", R}});
    for (const auto& row : t.rows) {
      const std::string from = fmt::format("{:g}", row.from_takeoff_m);
      if (!row.reached)
        errors.row({row.id, from, "not reached"});
      else if (!row.estimated)
        errors.row({row.id, from, "no estimate"});
      else
        errors.row({row.id, from, fmt::format("{:+.3f}", row.along), fmt::format("{:+.3f}", row.lateral),
                    fmt::format("{:+.3f}", row.vertical), fmt::format("{:.3f}", row.norm)});
    }
    o << errors.str();
    if (const MarkerRow* last = t.last())
      o << "\nAccumulated error at the last marker, " << last->id << " (" << fmt::format("{:g}", last->from_takeoff_m)
        << " m from take-off): " << fmt::format("{:+.3f}", last->along) << " m along, "
        << fmt::format("{:.3f}", last->norm) << " m 3D.\n";
    else
      o << "\nNo marker ahead of the take-off was reached with an estimate.\n";
    core::MarkdownTable coords({{"marker"},
                                {"true x", R},
                                {"true y", R},
                                {"true z", R},
                                {"est. x", R},
                                {"est. y", R},
                                {"est. z", R},
                                {"difference [m]", R}});
    for (const auto& row : t.rows) {
      if (!row.estimated) continue;
      std::vector<std::string> cells = {row.id};
      for (int i = 0; i < 3; ++i) cells.push_back(fmt::format("{:.3f}", row.marker_true(i)));
      for (int i = 0; i < 3; ++i) cells.push_back(fmt::format("{:.3f}", row.marker_estimated(i)));
      cells.push_back(fmt::format("{:.3f}", (row.marker_estimated - row.marker_true).norm()));
      coords.row(std::move(cells));
    }
    o << "\n### Marker coordinates, true and estimated\n\n" << coords.str();
  }
  if (r.map) o << "\n## 3D map\n\n" << r.map_name << " against " << r.reference_cloud_name << ": " << mapLine(*r.map);
  return o.str();
}

std::string reportSummary(const EvalReport& r) {
  const TrajectoryMetrics& m = r.metrics;
  auto line = [](const std::string& what, const Statistics& s, const char* unit) {
    return fmt::format("{}: rmse {:.4f} {}, mean {:.4f}, median {:.4f}, std {:.4f}, min {:.4f}, max {:.4f}\n", what,
                       s.rmse, unit, s.mean, s.median, s.std, s.min, s.max);
  };
  std::string out = "associated " + std::to_string(m.association.size()) + " of " + std::to_string(m.est_poses) +
                    " estimated poses; alignment " + toString(m.align_mode);
  if (m.align_mode == AlignMode::Sim3) out += " (scale " + fmt::format("{:.6f}", m.alignment.scale) + ")";
  out += "\n";
  out += line("APE translation", m.ape_translation.stats, "m");
  out += line("APE rotation", m.ape_rotation.stats, "deg");
  out += line("RPE translation (delta " + rpeDeltaText(r.params) + ")", m.rpe_translation.stats, "m");
  out += line("RPE rotation", m.rpe_rotation.stats, "deg");
  if (r.markers) {
    if (const MarkerRow* last = r.markers->last()) {
      out += fmt::format(
          "markers: accumulated error at {} ({:g} m from take-off at {}): along {:+.3f} m, lateral {:+.3f} m, "
          "vertical {:+.3f} m, 3D {:.3f} m\n",
          last->id, last->from_takeoff_m, r.markers->takeoff_id, last->along, last->lateral, last->vertical,
          last->norm);
    } else {
      out += "markers: no marker ahead of take-off at " + r.markers->takeoff_id + " was reached with an estimate\n";
    }
  }
  if (r.map) out += mapLine(*r.map);
  return out;
}

void writeReports(const std::string& dir, const EvalReport& r, const ReportOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw core::Error(dir, "", "cannot create the output folder: " + ec.message());
  core::writeFileAtomic(dir + "/eval.json", reportJson(r, options));
  core::writeFileAtomic(dir + "/eval.md", reportMarkdown(r));
}

}  // namespace adit::eval
