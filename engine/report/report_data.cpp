#include "engine/report/report_data.hpp"

#include <fmt/format.h>

#include <map>

#include "engine/bundle/bundle.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/report_header.hpp"
#include "engine/report/run_results.hpp"

namespace adit::report {
using nlohmann::json;

namespace {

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
    RunResults res = runResults(run->step, p.outputFolder(*run), run, &p);
    for (const std::string& w : res.read_problems) warnings.push_back(w);
    if (res.section.empty()) continue;
    res.item["task"] = t.at("id");
    res.item["output"] = t.value("output", "");
    r[res.section].push_back(res.item);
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
