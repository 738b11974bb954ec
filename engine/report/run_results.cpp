#include "engine/report/run_results.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "engine/core/atomic_file.hpp"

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
  if (j.contains("tilt") && j["tilt"].is_object()) out["tilt"] = j["tilt"].at("beams");  // older runs: none said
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

bool exists(const std::string& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

void localizeWarnings(const json& events, std::vector<Warning>& out) {
  for (const json& e : events) {
    const std::string kind = e.value("kind", "");
    const double t = e.value("t", 0.0);
    const std::string what = fmt::format("t = {:.1f} s: {}: {}", t, kind, e.value("reason", std::string()));
    if (kind == "delocalized" || kind == "off_map")
      out.push_back({what, true});
    else if (kind == "map_disagreement" || kind == "uncertain" || (kind == "global_localization" && t > 1.0))
      out.push_back({what, false});
  }
}

}  // namespace

std::string resultsSection(const std::string& step) {
  if (step == "slam") return "slam";
  if (step == "eval") return "eval";
  if (step == "grid") return "grids";
  if (step == "mapcheck") return "mapchecks";
  if (step == "localize") return "localization";
  if (step == "correct") return "corrections";
  if (step == "merge") return "merges";
  return "";
}

std::string stepOfFolder(const std::string& folder) {
  for (const auto& [file, step] : {std::pair<const char*, const char*>{"slam.json", "slam"},
                                   {"eval.json", "eval"},
                                   {"grid.json", "grid"},
                                   {"mapcheck.json", "mapcheck"},
                                   {"localize.json", "localize"},
                                   {"corrections.json", "correct"},
                                   {"diff.json", "merge"}})
    if (exists(folder + "/" + file)) return step;
  return "";
}

RunResults runResults(const std::string& step, const std::string& dir, const project::RunRecord* run,
                      const project::Project* p) {
  RunResults out;
  out.section = resultsSection(step);
  if (out.section.empty()) return out;
  json problems = json::array();
  ResultReader read(problems);
  json item = {{"run", run ? run->id : ""}, {"folder", dir}};
  const auto inputPath = [&](const char* name) -> std::string {
    const project::RunInput* in = run ? run->input(name) : nullptr;
    if (!in) return "";
    return p ? p->absolutePath(in->value) : in->value;
  };
  if (step == "slam") {
    item["slam"] = read.take(dir + "/slam.json", slamOf);
    if (item["slam"].is_object() && item["slam"]["degenerate_scans"].get<int>() > 0)
      out.warnings.push_back(
          {fmt::format("{} degenerate scans (the geometry could not place the LiDAR in some direction)",
                       item["slam"]["degenerate_scans"].get<int>()),
           false});
  } else if (step == "eval") {
    item["eval"] = read.take(dir + "/eval.json", evalOf);
    item["estimate"] = inputPath("est");
  } else if (step == "grid") {
    item["grid"] = read.take(dir + "/grid.json", gridOf);
  } else if (step == "mapcheck") {
    item["mapcheck"] = read.take(dir + "/mapcheck.json", mapcheckOf);
    item["map"] = inputPath("map");
    if (item["mapcheck"].is_object() && item["mapcheck"]["double_walls"].get<int>() > 0)
      out.warnings.push_back({fmt::format("{} double walls", item["mapcheck"]["double_walls"].get<int>()), false});
  } else if (step == "localize") {
    item["localize"] = read.take(dir + "/localize.json", localizeOf);
    item["events"] = read.take(dir + "/events.json", eventsOf);
    item["bundle"] = run ? run->input("bundle") != nullptr : exists(dir + "/bundle");
    if (item["events"].is_array()) localizeWarnings(item["events"], out.warnings);
  } else if (step == "correct") {
    item["correct"] = read.take(dir + "/corrections.json", correctionOf);
    item["accuracy"] = read.take(dir + "/accuracy.json", accuracyOf);
    item["map"] = inputPath("map");
    if (item["correct"].is_object() && item["correct"]["rejected"].get<int>() > 0)
      out.warnings.push_back({fmt::format("{} corrections rejected", item["correct"]["rejected"].get<int>()), false});
  } else if (step == "merge") {
    item["merge"] = read.take(dir + "/diff.json", mergeOf);
    if (item["merge"].is_object() && item["merge"]["refused"].get<bool>())
      out.warnings.push_back({"the merge was refused: " + item["merge"]["reason"].get<std::string>(), true});
  }
  json warnings = json::array();
  for (const Warning& w : out.warnings) warnings.push_back({{"text", w.text}, {"bad", w.bad}});
  item["warnings"] = warnings;
  out.item = item;
  for (const json& w : problems) out.read_problems.push_back(w.get<std::string>());
  return out;
}

}  // namespace adit::report
