#include "engine/report/report_html.hpp"

#include <fmt/format.h>

#include <mstch/mstch.hpp>

#include "engine/report/report_template.hpp"  // generated: kReportTemplate, kResultsTemplate
#include "engine/report/run_results.hpp"

namespace adit::report {
using nlohmann::json;

namespace {

// ---- values as cells ----------------------------------------------------------------------

std::string num(const json& v, int digits) {
  if (v.is_number()) return fmt::format("{:.{}f}", v.get<double>(), digits);
  if (v.is_null()) return "–";
  return v.is_string() ? v.get<std::string>() : v.dump();
}

json cell(const std::string& v, const std::string& cls = "") { return {{"v", v}, {"class", cls}}; }
json numCell(const json& v, int digits, const std::string& cls = "") {
  return cell(num(v, digits), cls.empty() ? "num" : "num " + cls);
}
json text(const json& v) { return cell(v.is_string() ? v.get<std::string>() : num(v, 3)); }

/// A table with its headers; rows are added with row().
struct Table {
  json t;
  Table(const std::string& caption, std::vector<std::string> headers)
      : t({{"caption", caption}, {"headers", headers}, {"rows", json::array()}}) {}
  void row(json cells, const std::string& cls = "") {
    t["rows"].push_back({{"cells", std::move(cells)}, {"class", cls}});
  }
};

/// A key-value table (one measured result per row).
struct Facts {
  Table table;
  explicit Facts(const std::string& caption) : table(caption, {"quantity", "value"}) {}
  void add(const std::string& what, const json& v, int digits = 3, const std::string& cls = "") {
    table.row({cell(what), v.is_number() ? numCell(v, digits, cls) : cell(v.is_null() ? "–" : text(v)["v"], cls)});
  }
};

json note(const std::string& text, const std::string& cls = "") { return {{"text", text}, {"class", cls}}; }

/// One part of a section: a heading, notes, tables and figures (every key present, so that
/// mustache never looks a missing one up in the enclosing section).
json part(const std::string& heading = "") {
  return {{"heading", heading}, {"notes", json::array()}, {"tables", json::array()}, {"figures", json::array()}};
}

json section(const std::string& id, const std::string& title, const std::string& intro = "") {
  return {{"id", id}, {"title", title}, {"intro", intro}, {"notes", json::array()}, {"parts", json::array()}};
}

void addFigures(json& p, const std::vector<Figure>& figures, const std::string& key) {
  for (const Figure& f : figures)
    if (f.key == key) p["figures"].push_back({{"file", f.file}, {"caption", f.caption}});
}

std::string taskTitle(const json& item) {
  return fmt::format("{} (run {})", item.at("task").get<std::string>(), item.at("run").get<std::string>());
}

// ---- sections ---------------------------------------------------------------------------

json mapsSection(const json& r) {
  json s = section("maps", "State of the maps",
                   "Each map's current version, how it was made, its review and whether a vehicle bundle of it "
                   "was exported.");
  json p = part();
  Table t("Maps", {"map", "kind", "current version", "made by", "parent", "review", "exported"});
  for (const json& m : r.at("maps")) {
    const json& v = m.at("versions").back();
    const std::string review = v.at("review");
    t.row({cell(m.at("id")), cell(m.at("kind")), cell(v.at("id")), cell(v.at("operation")),
           cell(v.at("parent").get<std::string>().empty() ? "–" : v.at("parent").get<std::string>()),
           cell(review, review == "signed" ? "good"
                        : review == "open" ? "bad"
                                           : "warn"),
           cell(v.at("exported").get<bool>() ? "yes" : "no")});
  }
  p["tables"].push_back(t.t);
  for (const json& m : r.at("maps")) {
    Table h("Version history of " + m.at("id").get<std::string>(),
            {"version", "operation", "parent", "run", "created", "review", "exported"});
    for (const json& v : m.at("versions"))
      h.row({cell(v.at("id")), cell(v.at("operation")), cell(v.at("parent")), cell(v.at("run")), cell(v.at("created")),
             cell(v.at("review")), cell(v.at("exported").get<bool>() ? "yes" : "no")});
    p["tables"].push_back(h.t);
  }
  s["parts"].push_back(p);
  return s;
}

json tasksSection(const json& r) {
  json s = section("steps", "Steps",
                   "Every task of the recipe: skipped tasks had the inputs (by content hash) and parameters of a run "
                   "the project had already finished.");
  json p = part();
  Table t("Tasks", {"task", "step", "status", "seconds", "run", "its run took [s]", "output", "message"});
  double total = 0;
  for (const json& k : r.at("tasks")) {
    const std::string status = k.at("status");
    total += k.at("seconds").get<double>();
    t.row({cell(k.at("id")), cell(k.at("what")), cell(status), numCell(k.at("seconds"), 1), cell(k.at("run")),
           numCell(k.value("run_seconds", json()), 1), cell(k.at("output")), cell(k.at("message"))},
          status == "failed" || status == "cancelled" ? "bad"
          : status == "skipped"                       ? "skipped"
          : status == "not reached"                   ? "warn"
                                                      : "");
  }
  p["notes"].push_back(note(fmt::format("{:.1f} s in the tasks that ran this time.", total)));
  p["tables"].push_back(t.t);
  if (!r.at("logs").empty()) {
    Table l("Logs", {"log", "folder", "simulated this run", "seconds"});
    for (const json& g : r.at("logs"))
      l.row({cell(g.at("name")), cell(g.at("folder")), cell(g.at("simulated").get<bool>() ? "yes" : "no (cached)"),
             numCell(g.at("seconds"), 1)});
    p["tables"].push_back(l.t);
  }
  s["parts"].push_back(p);
  return s;
}

void slamParts(const json& r, json& s, const std::vector<Figure>& figures) {
  for (const json& item : r.at("slam")) {
    json p = part("SLAM " + taskTitle(item));
    const json& n = item.at("slam");
    if (!n.is_null()) {
      Facts f("Mapping");
      f.add("trajectory length [m]", n.at("length_m"), 1);
      f.add("scans processed", n.at("scans"), 0);
      f.add("degenerate scans", n.at("degenerate_scans"), 0);
      f.add("keyframes", n.at("keyframes"), 0);
      f.add("loop closures accepted / candidates",
            fmt::format("{} / {}", n.at("loops_accepted").get<int>(), n.at("loop_candidates").get<int>()));
      f.add("map points", n.at("map_points"), 0);
      f.add("per-scan time median / p95 [ms]",
            fmt::format("{:.1f} / {:.1f}", n.at("timing_ms").at("median").get<double>(),
                        n.at("timing_ms").at("p95").get<double>()));
      f.add("peak memory [MB]", n.at("peak_rss_mb"), 0);
      p["tables"].push_back(f.table.t);
    }
    addFigures(p, figures, "slam:" + item.at("task").get<std::string>());
    s["parts"].push_back(p);
  }
  for (const json& item : r.at("eval")) {
    json p = part("Trajectory accuracy " + taskTitle(item));
    const json& n = item.at("eval");
    if (n.is_null()) continue;
    Facts f("Against the ground truth (" + n.at("alignment").get<std::string>() + " alignment, " +
            std::to_string(n.at("poses").get<int>()) + " poses)");
    f.add("APE translation RMSE [m]", n.at("ape_rmse_m"), 4);
    f.add("APE translation max [m]", n.at("ape_max_m"), 4);
    f.add("APE rotation RMSE [deg]", n.at("ape_rotation_rmse_deg"), 3);
    f.add("RPE translation RMSE [m] (delta " + n.at("rpe_delta").get<std::string>() + ")", n.at("rpe_rmse_m"), 4);
    f.add("RPE rotation RMSE [deg]", n.at("rpe_rotation_rmse_deg"), 3);
    if (n.contains("map")) {
      f.add("3D map to the true surface: mean [m]", n["map"].at("mean_m"), 4);
      f.add("3D map to the true surface: p95 [m]", n["map"].at("p95_m"), 4);
      f.add("3D map points within 10 cm", n["map"].at("within_10cm"), 4);
    }
    p["tables"].push_back(f.table.t);
    s["parts"].push_back(p);
  }
}

void gridParts(const json& r, json& s, const std::vector<Figure>& figures) {
  for (const json& item : r.at("grids")) {
    json p = part("Grid " + taskTitle(item));
    const json& n = item.at("grid");
    if (!n.is_null()) {
      Facts f("Grid map " + item.at("output").get<std::string>());
      f.add("method", n.at("method"));
      f.add("size [cells]", fmt::format("{} x {} at {} m", n.at("width").get<int>(), n.at("height").get<int>(),
                                        n.at("resolution").get<double>()));
      f.add("scans mapped (share)", n.at("scan_coverage"), 3);
      f.add("mapping time [s]", n.at("mapping_s"), 2);
      p["tables"].push_back(f.table.t);
    }
    addFigures(p, figures, "grid:" + item.at("task").get<std::string>());
    s["parts"].push_back(p);
  }
  for (const json& item : r.at("mapchecks")) {
    json p = part("Grid against the true map " + taskTitle(item));
    const json& n = item.at("mapcheck");
    if (n.is_null()) continue;
    Facts f("Map quality");
    f.add("wall distance mean [m]", n.at("wall_distance_mean_m"), 4);
    f.add("wall distance p95 [m]", n.at("wall_distance_p95_m"), 3);
    f.add("double walls (count, length [m])",
          fmt::format("{}, {:.2f}", n.at("double_walls").get<int>(), n.at("double_wall_length_m").get<double>()), 3,
          n.at("double_walls").get<int>() > 0 ? "warn" : "");
    f.add("omega (Birk-Carpin agreement)", n.at("omega"), 4);
    f.add("wall precision / recall",
          fmt::format("{:.3f} / {:.3f}", n.at("precision").get<double>(), n.at("recall").get<double>()));
    p["tables"].push_back(f.table.t);
    s["parts"].push_back(p);
  }
}

void localizationParts(const json& r, json& s, const std::vector<Figure>& figures) {
  for (const json& item : r.at("localization")) {
    json p =
        part(std::string(item.value("bundle", false) ? "Replay on the bundle " : "Localization ") + taskTitle(item));
    const json& n = item.at("localize");
    if (n.is_null()) continue;
    Facts f("AMCL replay");
    f.add("log / replay time [s]",
          fmt::format("{:.1f} / {:.1f}", n.at("log_s").get<double>(), n.at("replay_s").get<double>()));
    f.add("filter update median [ms]", n.at("update_ms_median"), 2);
    if (n.contains("tilt")) f.add("beams' tilt", n["tilt"]);
    f.add("delocalized / recovered",
          fmt::format("{} / {}", n.at("delocalized").get<int>(), n.at("recovered").get<int>()), 0,
          n.at("delocalized").get<int>() > 0 ? "warn" : "");
    f.add("time with the walls above " + num(n.at("wall_clearance").at("threshold_m"), 2) + " m",
          n.at("wall_clearance").at("share_of_time_above"), 3);
    if (n.contains("accuracy")) {
      const json& a = n["accuracy"];
      f.add("position RMSE [m]", a.at("position_rmse_m"), 4);
      f.add("position p95 / max [m]",
            fmt::format("{:.3f} / {:.3f}", a.at("position_p95_m").get<double>(), a.at("position_max_m").get<double>()));
      f.add("heading RMSE [deg]", a.at("heading_rmse_deg"), 3);
      f.add("lost episodes (longest [s])",
            fmt::format("{} ({:.1f})", a.at("lost_episodes").get<int>(), a.at("longest_episode_s").get<double>()), 0,
            a.at("lost_episodes").get<int>() > 0 ? "bad" : "");
    }
    p["tables"].push_back(f.table.t);
    Table e("Events", {"t [s]", "event", "reason"});
    for (const json& ev : item.value("events", json::array())) {
      const std::string kind = ev.at("kind");
      e.row({numCell(ev.at("t"), 1), cell(kind), cell(ev.at("reason"))}, kind == "delocalized" ? "bad"
                                                                         : kind == "initialized" || kind == "recovered"
                                                                             ? ""
                                                                             : "warn");
    }
    p["tables"].push_back(e.t);
    addFigures(p, figures, "localize:" + item.at("task").get<std::string>());
    s["parts"].push_back(p);
  }
}

void correctionParts(const json& r, json& s, const std::vector<Figure>& figures) {
  for (const json& item : r.at("corrections")) {
    json p = part("Correction " + taskTitle(item));
    const json& n = item.at("correct");
    if (!n.is_null()) {
      Facts f("Prior-map correction");
      f.add("start found by",
            fmt::format("{} (score {:.3f}, {:.2f} s)", n.at("start").at("method").get<std::string>(),
                        n.at("start").at("score").get<double>(), n.at("start").at("seconds").get<double>()));
      f.add("corrections accepted / rejected",
            fmt::format("{} / {}", n.at("accepted").get<int>(), n.at("rejected").get<int>()), 0,
            n.at("rejected").get<int>() > 0 ? "warn" : "");
      for (const auto& [test, count] : n.at("rejected_by_test").items()) f.add("rejected by " + test, count, 0, "warn");
      f.add("per correction median / p95 [ms]",
            fmt::format("{:.2f} / {:.2f}", n.at("timing_ms").at("median").get<double>(),
                        n.at("timing_ms").at("p95").get<double>()));
      f.add("output / odometry rate [Hz]", fmt::format("{:.1f} / {:.1f}", n.at("output_rate_hz").get<double>(),
                                                       n.at("odometry_rate_hz").get<double>()));
      p["tables"].push_back(f.table.t);
    }
    const json& a = item.value("accuracy", json());
    if (!a.is_null()) {
      Table m("Markers (take-off " + a.at("takeoff").get<std::string>() + "): distance to the true position",
              {"marker", "from take-off [m]", "odometry only [m]", "corrected [m]"});
      for (const json& k : a.at("markers"))
        m.row({cell(k.at("id")), numCell(k.at("from_takeoff_m"), 0), numCell(k.at("odometry_m"), 3),
               numCell(k.at("corrected_m"), 3, k.at("corrected_m").get<double>() > 0.10 ? "bad" : "good")});
      p["tables"].push_back(m.t);
      Table e("Every pose against the truth", {"trajectory", "RMSE [m]", "max [m]"});
      for (const char* k : {"odometry", "live", "corrected"})
        if (a.at("position_error").contains(k))
          e.row({cell(k), numCell(a["position_error"][k].at("rmse_m"), 3),
                 numCell(a["position_error"][k].at("max_m"), 3)});
      p["tables"].push_back(e.t);
    }
    addFigures(p, figures, "correct:" + item.at("task").get<std::string>());
    s["parts"].push_back(p);
  }
}

void mergeParts(const json& r, json& s, const std::vector<Figure>& figures) {
  for (const json& item : r.at("merges")) {
    json p = part("Merge " + taskTitle(item) + " → " + item.at("output").get<std::string>());
    const json& n = item.at("merge");
    if (n.is_null()) continue;
    if (n.at("refused").get<bool>()) p["notes"].push_back(note("Refused: " + n.at("reason").get<std::string>(), "bad"));
    Facts f("Alignment and change");
    const json& t = n.at("transform");
    f.add("transform found (x, y [m], yaw [deg])", fmt::format("{:.3f}, {:.3f}, {:.3f}", t.at("x").get<double>(),
                                                               t.at("y").get<double>(), t.at("yaw_deg").get<double>()));
    f.add("wall correlation", n.at("correlation"), 3);
    f.add("omega in the overlap (walls)",
          fmt::format("{:.4f} ({:.4f})", n.at("omega").get<double>(), n.at("wall_omega").get<double>()));
    f.add("changed area [m²] (regions)",
          fmt::format("{:.1f} ({})", n.at("changed_area_m2").get<double>(), n.at("regions").size()));
    if (n.contains("truth")) {
      f.add("merged map against the truth: omega", n["truth"].at("omega"), 4);
      f.add("merged map against the truth: wall distance mean [m]", n["truth"].at("wall_distance_mean_m"), 4);
      f.add("merged map against the truth: double wall length [m]", n["truth"].at("double_wall_length_m"), 2);
    }
    p["tables"].push_back(f.table.t);
    addFigures(p, figures, "merge:" + item.at("task").get<std::string>());
    s["parts"].push_back(p);
  }
}

json reviewSection(const json& r) {
  json s = section("review", "Review",
                   "The human consistency check of each map version: the automatic findings, the engineer's "
                   "decisions and the sign-off.");
  for (const json& rv : r.at("reviews")) {
    json p = part("Review of " + rv.at("map").get<std::string>() + "@" + rv.at("version").get<std::string>() + ": " +
                  rv.at("state").get<std::string>());
    if (rv.contains("signoff")) {
      const json& so = rv["signoff"];
      p["notes"].push_back(note("Signed by " + so.at("name").get<std::string>() + " (" +
                                so.at("role").get<std::string>() + ") on " + so.at("time").get<std::string>() + ": “" +
                                so.at("statement").get<std::string>() + "”"));
    } else {
      p["notes"].push_back(
          note(fmt::format("Not signed; {} blocking finding(s) open.", rv.at("open_blocking").get<int>()),
               rv.at("open_blocking").get<int>() > 0 ? "bad" : "warn"));
    }
    Table k("Findings by kind", {"kind", "open", "accepted", "fixed"});
    for (const json& b : rv.at("by_kind"))
      k.row({cell(b.at("kind")), numCell(b.at("open"), 0), numCell(b.at("accepted"), 0), numCell(b.at("fixed"), 0)});
    p["tables"].push_back(k.t);
    Table f("Findings", {"id", "kind", "severity", "status", "where (x, y [m])", "summary", "note"});
    for (const json& x : rv.at("findings")) {
      const json& b = x.at("bbox");
      const std::string sev = x.at("severity"), status = x.at("status");
      f.row({cell(x.at("id")), cell(x.at("kind")), cell(sev), cell(status),
             cell(fmt::format("{:.1f}–{:.1f}, {:.1f}–{:.1f}", b.at("x_min").get<double>(), b.at("x_max").get<double>(),
                              b.at("y_min").get<double>(), b.at("y_max").get<double>())),
             cell(x.at("summary")), cell(x.at("note"))},
            status != "open"    ? ""
            : sev == "blocking" ? "bad"
            : sev == "warning"  ? "warn"
                                : "");
    }
    p["tables"].push_back(f.t);
    s["parts"].push_back(p);
  }
  return s;
}

json bundleSection(const json& r) {
  json s =
      section("bundles", "Vehicle bundles", "What leaves the workstation: signed map bundles and their manifests.");
  json p = part();
  Table t("Bundles", {"file", "map", "version", "created", "key", "review", "files", "size [kB]", "SHA-256"});
  for (const json& b : r.at("bundles")) {
    const bool demo = b.value("demo_key", false), forced = b.value("forced", false);
    const std::string review = b.value("review_signed", false) ? "signed by " + b.value("signed_by", std::string())
                               : forced                        ? "NOT signed (forced)"
                                                               : "none";
    t.row({cell(b.at("file")), cell(b.at("map")), cell(b.at("version")), cell(b.at("created")),
           cell(b.at("key_id").get<std::string>() + (demo ? " (demo key)" : ""), demo ? "warn" : ""),
           cell(review, forced ? "bad" : ""), numCell(b.value("files", json()), 0),
           numCell(b.contains("bytes") ? json(b["bytes"].get<double>() / 1e3) : json(), 1),
           cell(b.at("sha256").get<std::string>().substr(0, 16))});
    if (demo)
      p["notes"].push_back(note("Bundle " + b.at("file").get<std::string>() +
                                    " is signed with a demo key made in the project: a vehicle must not trust it.",
                                "warn"));
  }
  p["tables"].push_back(t.t);
  s["parts"].push_back(p);
  return s;
}

// ---- json to mstch -------------------------------------------------------------------------

mstch::node toNode(const json& j) {
  switch (j.type()) {
    case json::value_t::object: {
      mstch::map m;
      for (const auto& [k, v] : j.items()) m.emplace(k, toNode(v));
      return m;
    }
    case json::value_t::array: {
      mstch::array a;
      for (const json& v : j) a.push_back(toNode(v));
      return a;
    }
    case json::value_t::string: return j.get<std::string>();
    case json::value_t::boolean: return j.get<bool>();
    case json::value_t::null: return false;
    default: return j.dump();
  }
}

}  // namespace

json reportView(const json& r, const std::vector<Figure>& figures, const std::vector<std::string>& figureNotes) {
  json v;
  v["title"] = "Adit report: " + r.at("project").at("name").get<std::string>();
  v["project_name"] = r.at("project").at("name"), v["project_folder"] = r.at("project").at("folder");
  v["recipe_name"] = r.at("recipe").at("name"), v["recipe_file"] = r.at("recipe").at("file");
  v["recipe_description"] = r.at("recipe").value("description", "");
  v["started"] = r.at("started"), v["finished"] = r.at("finished");
  v["tool"] = r.at("tool"), v["created"] = r.at("created");
  int failed = 0, skipped = 0, ran = 0;
  for (const json& t : r.at("tasks")) {
    const std::string st = t.at("status");
    ran += st == "ran", skipped += st == "skipped", failed += st != "ran" && st != "skipped";
  }
  const bool ok = r.at("ok").get<bool>();
  v["verdict_class"] = ok ? "ok" : "bad";
  v["verdict"] = ok ? fmt::format("Every task finished: {} ran, {} skipped (unchanged).", ran, skipped)
                    : fmt::format("The pipeline stopped: {} task(s) failed or were not reached ({} ran, {} skipped).",
                                  failed, ran, skipped);
  json sections = json::array();
  sections.push_back(mapsSection(r));
  sections.push_back(tasksSection(r));
  json maps3d = section("slam", "3D maps and trajectories",
                        "LiDAR-inertial SLAM: the 3D map, top and side views coloured by height, with the trajectory.");
  slamParts(r, maps3d, figures);
  json grids = section("grids", "2D occupancy grids", "The grid maps with the trajectory they were built from.");
  gridParts(r, grids, figures);
  json loc = section("localization", "Localization",
                     "AMCL replays on the grids: statistics, events, the standard deviation over time and the "
                     "room-and-pillar paper's histograms.");
  localizationParts(r, loc, figures);
  json cor = section("correction", "Prior-map correction",
                     "The drone paper's correction of the LiDAR-inertial odometry against a prior map.");
  correctionParts(r, cor, figures);
  json merges = section("merges", "Map updates", "Merges of update maps after blasting, the changed regions outlined.");
  mergeParts(r, merges, figures);
  for (json* s : {&maps3d, &grids, &loc, &cor, &merges})
    if (!(*s)["parts"].empty()) sections.push_back(*s);
  if (!r.at("reviews").empty()) sections.push_back(reviewSection(r));
  if (!r.at("bundles").empty()) sections.push_back(bundleSection(r));
  for (const std::string& n : figureNotes) sections[0]["notes"].push_back(note(n, "warn"));
  v["sections"] = sections;
  v["warnings"] = r.at("warnings");
  v["has_warnings"] = !r.at("warnings").empty();
  return v;
}

std::string renderReportHtml(const json& report, const std::vector<Figure>& figures,
                             const std::vector<std::string>& figureNotes) {
  return mstch::render(kReportTemplate, toNode(reportView(report, figures, figureNotes)));
}

std::string runResultsHtml(const RunResults& results, const std::string& title, const std::string& subtitle,
                           const std::vector<Figure>& figures, int figureWidth) {
  // The section builders read a report: one with just this run in its list.
  json r = {{"slam", json::array()},      {"eval", json::array()},         {"grids", json::array()},
            {"mapchecks", json::array()}, {"localization", json::array()}, {"corrections", json::array()},
            {"merges", json::array()}};
  json item = results.item;
  if (!item.contains("task")) item["task"] = "run";
  if (!item.contains("output")) item["output"] = "";
  const std::string key = results.section;
  const std::vector<Figure>& placed = figures;
  json s = section("results", title);
  if (!key.empty()) {
    r[key].push_back(item);
    if (key == "slam" || key == "eval") slamParts(r, s, placed);
    if (key == "grids" || key == "mapchecks") gridParts(r, s, placed);
    if (key == "localization") localizationParts(r, s, placed);
    if (key == "corrections") correctionParts(r, s, placed);
    if (key == "merges") mergeParts(r, s, placed);
  }
  json parts = s["parts"];
  for (json& p : parts)
    for (json& f : p["figures"]) f["width"] = std::to_string(figureWidth);
  json warnings = json::array();
  for (const Warning& w : results.warnings) warnings.push_back({{"text", w.text}, {"class", w.bad ? "bad" : "warn"}});
  const json v = {{"title", title},
                  {"subtitle", subtitle},
                  {"warnings", warnings},
                  {"parts", parts},
                  {"problems", results.read_problems}};
  return mstch::render(kResultsTemplate, toNode(v));
}

}  // namespace adit::report
