#include "engine/report/report_data.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <map>

#include "engine/bundle/bundle.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/report_header.hpp"

namespace adit::report {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// Reads one result file of a run; a missing or damaged one is a warning, not a failure of
/// the report (the step's own run said how it ended).
class ResultReader {
 public:
  explicit ResultReader(json& warnings) : warnings_(warnings) {}

  json read(const std::string& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) return json();
    try {
      return json::parse(core::readFile(path));
    } catch (const std::exception& e) {
      warnings_.push_back(path + ": could not be read (" + e.what() + ")");
      return json();
    }
  }

  /// `f(j)` copies numbers out of j; a missing key is a warning naming the file.
  template <class F>
  json take(const std::string& path, F&& f) {
    const json j = read(path);
    if (j.is_null()) return json();
    try {
      return f(j);
    } catch (const std::exception& e) {
      warnings_.push_back(path + ": " + e.what());
      return json();
    }
  }

 private:
  json& warnings_;
};

json slamOf(const json& j) {
  return {{"length_m", j.at("length_m")},
          {"mode", j.at("mode")},
          {"scans", j.at("scans").at("processed")},
          {"degenerate_scans", j.at("scans").at("degenerate")},
          {"keyframes", j.at("loop_closure").at("keyframes")},
          {"loop_candidates", j.at("loop_closure").at("candidates")},
          {"loops_accepted", j.at("loop_closure").at("accepted")},
          {"map_points", j.at("map").at("points")},
          {"timing_ms", j.at("timing_ms")},
          {"peak_rss_mb", j.value("peak_rss_mb", 0.0)}};
}

json evalOf(const json& j) {
  json out = {{"poses", j.at("association").at("pairs")},
              {"reference_length_m", j.at("association").at("reference_length_m")},
              {"alignment", j.at("alignment").at("mode")},
              {"ape_rmse_m", j.at("ape").at("translation_part").at("rmse")},
              {"ape_max_m", j.at("ape").at("translation_part").at("max")},
              {"ape_rotation_rmse_deg", j.at("ape").at("rotation_angle").at("rmse")},
              {"rpe_rmse_m", j.at("rpe").at("translation_part").at("rmse")},
              {"rpe_rotation_rmse_deg", j.at("rpe").at("rotation_angle").at("rmse")},
              {"rpe_delta", fmt::format("{:g} {}", j.at("rpe").at("delta").get<double>(),
                                        j.at("rpe").at("delta_unit").get<std::string>())}};
  if (j.contains("map_accuracy") && j["map_accuracy"].is_object()) {
    const json& m = j["map_accuracy"];
    out["map"] = {{"mean_m", m.at("mean_m")},
                  {"p95_m", m.at("p95_m")},
                  {"rmse_m", m.at("rmse_m")},
                  {"within_10cm", m.at("within_10cm")}};
  }
  return out;
}

json gridOf(const json& j) {
  return {{"method", j.at("method")},
          {"width", j.at("map").at("width")},
          {"height", j.at("map").at("height")},
          {"resolution", j.at("map").at("resolution")},
          {"scan_coverage", j.at("scans").at("coverage")},
          {"mapping_s", j.at("timing").at("mapping_s")}};
}

json mapcheckOf(const json& j) {
  return {{"wall_distance_mean_m", j.at("wall_distance").at("mean")},
          {"wall_distance_p95_m", j.at("wall_distance").at("p95")},
          {"double_walls", j.at("double_walls").at("count")},
          {"double_wall_length_m", j.at("double_walls").at("length")},
          {"omega", j.at("omega").at("value")},
          {"precision", j.at("precision")},
          {"recall", j.at("recall")}};
}

json localizeOf(const json& j) {
  json out = {{"replay_s", j.at("timing").at("replay_s")},
              {"log_s", j.at("timing").at("log_s")},
              {"update_ms_median", j.at("timing").at("update_ms_median")},
              {"delocalized", j.at("events").at("delocalized")},
              {"recovered", j.at("events").at("recovered")},
              {"histograms", j.at("histograms")},
              {"wall_clearance", j.at("wall_clearance")}};
  if (j.contains("accuracy") && j["accuracy"].is_object()) {
    const json& a = j["accuracy"];
    out["accuracy"] = {{"poses", a.at("poses")},
                       {"position_rmse_m", a.at("position_rmse_m")},
                       {"position_p95_m", a.at("position_p95_m")},
                       {"position_max_m", a.at("position_max_m")},
                       {"heading_rmse_deg", a.at("heading_rmse_deg")},
                       {"tracking_position_rmse_m", a.at("tracking_position_rmse_m")},
                       {"tracking_heading_rmse_deg", a.at("tracking_heading_rmse_deg")},
                       {"episodes", a.at("episodes")},
                       {"lost_episodes", a.at("episodes").size()},
                       {"longest_episode_s", a.at("longest_episode_s")}};
  }
  return out;
}

json eventsOf(const json& j) {
  json out = json::array();
  for (const json& e : j.at("events"))
    out.push_back(
        {{"t", e.at("t")}, {"time", e.at("time")}, {"kind", e.at("kind")}, {"reason", e.value("reason", "")}});
  return out;
}

json correctionOf(const json& c) {
  return {{"accepted", c.at("corrections").at("accepted")},
          {"rejected", c.at("corrections").at("rejected")},
          {"rejected_by_test", c.at("corrections").value("rejected_by_test", json::object())},
          {"start",
           {{"method", c.at("initial_alignment").at("method")},
            {"score", c.at("initial_alignment").value("score", 0.0)},
            {"seconds", c.at("initial_alignment").value("seconds", 0.0)}}},
          {"timing_ms", c.at("timing_ms")},
          {"output_rate_hz", c.at("output").at("live_rate_hz")},
          {"live_poses", c.at("output").at("live_poses")},
          {"odometry_poses", c.at("output").at("odometry_poses")},
          {"odometry_rate_hz", c.at("output").at("odometry_rate_hz")}};
}

json accuracyOf(const json& a) {
  json markers = json::array();
  const json& odo = a.at("markers").at("odometry");
  const json& cor = a.at("markers").at("corrected");
  for (std::size_t i = 0; i < cor.size(); ++i)
    markers.push_back({{"id", cor[i].at("id")},
                       {"from_takeoff_m", cor[i].at("from_takeoff_m")},
                       {"odometry_m", i < odo.size() ? odo[i].at("error_m") : json()},
                       {"corrected_m", cor[i].at("error_m")}});
  return {{"takeoff", a.at("markers").value("takeoff", "")},
          {"markers", markers},
          {"position_error", a.at("position_error")}};
}

json mergeOf(const json& d) {
  json regions = json::array();
  if (d.contains("diff"))
    for (const json& r : d["diff"].at("regions"))
      regions.push_back({{"area_m2", r.at("area_m2")}, {"bbox", r.at("bbox")}});
  json out = {{"refused", d.at("refused")},
              {"reason", d.value("reason", "")},
              {"correlation", d.at("alignment").at("correlation")},
              {"transform", d.at("alignment").at("transform")},
              {"omega", d.at("overlap").at("omega")},
              {"wall_omega", d.at("overlap").at("wall_omega")},
              {"changed_area_m2", d.contains("diff") ? d["diff"].at("changed_area_m2") : json(0.0)},
              {"kept_cells_differing_from_base", d.at("merge").at("kept_cells_differing_from_base")},
              {"regions", regions}};
  if (d.contains("truth") && d["truth"].is_object())
    out["truth"] = {{"omega", d["truth"].at("omega")},
                    {"wall_distance_mean_m", d["truth"].at("wall_distance").at("mean")},
                    {"wall_distance_mean_cells", d["truth"].at("wall_distance_mean_cells")},
                    {"double_wall_length_m", d["truth"].at("double_wall_length_m")}};
  return out;
}

json reviewOf(const review::Review& r) {
  std::map<std::string, std::map<std::string, int>> counts;  // kind -> status -> n
  for (const review::Finding& f : r.findings) ++counts[f.kind][f.status];
  json kinds = json::array();
  for (const auto& [kind, byStatus] : counts) {
    json k = {{"kind", kind}, {"open", 0}, {"accepted", 0}, {"fixed", 0}};
    for (const auto& [status, n] : byStatus) k[status] = n;
    kinds.push_back(k);
  }
  json findings = json::array();
  for (const review::Finding& f : r.findings)
    findings.push_back({{"id", f.id},
                        {"kind", f.kind},
                        {"severity", f.severity},
                        {"status", f.status},
                        {"summary", f.summary},
                        {"note", f.note},
                        {"bbox", {{"x_min", f.x_min}, {"y_min", f.y_min}, {"x_max", f.x_max}, {"y_max", f.y_max}}}});
  json out = {{"map", r.map_id},      {"version", r.version}, {"state", r.state()},
              {"findings", findings}, {"by_kind", kinds},     {"open_blocking", r.openBlocking().size()}};
  if (r.signoff)
    out["signoff"] = {{"name", r.signoff->name},
                      {"role", r.signoff->role},
                      {"time", r.signoff->time},
                      {"statement", r.signoff->statement}};
  return out;
}

}  // namespace

json buildReport(const project::Project& p, const std::string& stateFile) {
  json state;
  try {
    state = json::parse(core::readFile(stateFile));
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(stateFile, "", std::string("not a pipeline state file: ") + e.what());
  }
  core::checkReportHeader(state, "adit-pipeline-state", 1, stateFile);
  json r = core::reportHeader(kReportFormat, kReportFormatVersion);
  json warnings = json::array();
  ResultReader read(warnings);
  r["project"] = {{"name", p.name()}, {"folder", p.folder()}};
  r["recipe"] = state.at("recipe");
  r["started"] = state.at("started"), r["finished"] = state.at("finished");
  r["tasks"] = state.at("tasks");
  // A skipped task took no time now; what its run took when it ran is said beside it.
  for (json& t : r["tasks"]) {
    const project::RunRecord* run = p.run(t.value("run", ""));
    t["run_seconds"] = run ? json(run->duration_s) : json();
  }
  r["logs"] = state.at("logs");
  bool ok = true;
  for (const json& t : r["tasks"]) ok = ok && (t.at("status") == "ran" || t.at("status") == "skipped");
  r["ok"] = ok;
  for (const char* k : {"slam", "eval", "grids", "mapchecks", "localization", "corrections", "merges"})
    r[k] = json::array();

  for (const json& t : state.at("tasks")) {
    const project::RunRecord* run = p.run(t.value("run", ""));
    if (!run || run->status != project::RunStatus::Succeeded) continue;
    const std::string dir = p.outputFolder(*run);
    const std::string what = t.at("what");
    json item = {{"task", t.at("id")}, {"run", run->id}, {"folder", dir}, {"output", t.value("output", "")}};
    json numbers;
    if (what == "slam") {
      numbers = read.take(dir + "/slam.json", slamOf);
      item["slam"] = numbers;
      r["slam"].push_back(item);
    } else if (what == "eval") {
      numbers = read.take(dir + "/eval.json", evalOf);
      if (const project::RunInput* est = run->input("est")) item["estimate"] = est->value;
      item["eval"] = numbers;
      r["eval"].push_back(item);
    } else if (what == "grid") {
      numbers = read.take(dir + "/grid.json", gridOf);
      item["grid"] = numbers;
      r["grids"].push_back(item);
    } else if (what == "mapcheck") {
      numbers = read.take(dir + "/mapcheck.json", mapcheckOf);
      if (const project::RunInput* m = run->input("map")) item["map"] = p.absolutePath(m->value);
      item["mapcheck"] = numbers;
      r["mapchecks"].push_back(item);
    } else if (what == "localize") {
      numbers = read.take(dir + "/localize.json", localizeOf);
      item["events"] = read.take(dir + "/events.json", eventsOf);
      item["bundle"] = run->input("bundle") != nullptr;
      item["localize"] = numbers;
      r["localization"].push_back(item);
    } else if (what == "correct") {
      numbers = read.take(dir + "/corrections.json", correctionOf);
      item["accuracy"] = read.take(dir + "/accuracy.json", accuracyOf);
      if (const project::RunInput* m = run->input("map")) item["map"] = p.absolutePath(m->value);
      item["correct"] = numbers;
      r["corrections"].push_back(item);
    } else if (what == "merge") {
      numbers = read.take(dir + "/diff.json", mergeOf);
      item["merge"] = numbers;
      r["merges"].push_back(item);
    }
  }

  json maps = json::array();
  for (const project::MapRecord& m : p.maps()) {
    json versions = json::array();
    for (const project::MapVersion& v : m.versions) {
      const review::Review* rv = p.reviewOf(m.id, v.id);
      bool exported = false;
      for (const project::BundleRecord& b : p.bundles()) exported = exported || (b.map_id == m.id && b.version == v.id);
      versions.push_back({{"id", v.id},
                          {"operation", v.operation},
                          {"parent", v.parent},
                          {"created", v.created},
                          {"run", v.run},
                          {"path", p.absolutePath(v.path)},
                          {"review", rv ? rv->state() : "not reviewed"},
                          {"exported", exported}});
    }
    maps.push_back({{"id", m.id}, {"kind", project::toString(m.kind)}, {"versions", versions}});
  }
  r["maps"] = maps;
  json reviews = json::array();
  for (const review::Review& rv : p.reviews()) reviews.push_back(reviewOf(rv));
  r["reviews"] = reviews;
  json bundles = json::array();
  for (const project::BundleRecord& b : p.bundles()) {
    json item = {{"file", b.file},     {"map", b.map_id},    {"version", b.version}, {"created", b.created},
                 {"key_id", b.key_id}, {"forced", b.forced}, {"sha256", b.sha256}};
    try {
      const bundle::BundleSummary s = bundle::readBundleSummary(b.file);
      item["bytes"] = s.bytes, item["files"] = s.files.size(), item["review_signed"] = s.review_signed;
      item["signed_by"] = s.signed_by, item["demo_key"] = s.demo_key;
      item["grid"] = {{"width", s.width}, {"height", s.height}, {"resolution", s.resolution}};
    } catch (const core::Error& e) {
      warnings.push_back(e.what());
    }
    bundles.push_back(item);
  }
  r["bundles"] = bundles;
  r["warnings"] = warnings;
  return r;
}

}  // namespace adit::report
