#include "engine/review/review.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"
#include "engine/core/json_text.hpp"
#include "engine/core/markdown_table.hpp"
#include "engine/core/report_header.hpp"
#include "engine/core/utc_time.hpp"

namespace adit::review {
namespace {

using nlohmann::json;

const std::string& text(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_string())
    throw core::Error(where, std::string("key '") + key + "'", "missing or not text");
  return j[key].get_ref<const std::string&>();
}

double number(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_number())
    throw core::Error(where, std::string("key '") + key + "'", "missing or not a number");
  return j[key].get<double>();
}

}  // namespace

const Finding* Review::finding(const std::string& id) const {
  for (const Finding& f : findings)
    if (f.id == id) return &f;
  return nullptr;
}

std::vector<const Finding*> Review::openBlocking() const {
  std::vector<const Finding*> out;
  for (const Finding& f : findings)
    if (f.severity == "blocking" && f.status == "open") out.push_back(&f);
  return out;
}

std::string Review::state() const {
  if (signoff) return "signed";
  for (const Finding& f : findings)
    if (f.status == "open") return openBlocking().empty() ? "ready" : "open";
  return "ready";
}

void setStatus(Review& r, const std::string& id, const std::string& status, const std::string& note) {
  if (r.signoff)
    throw core::Error("", "review of " + r.map_id + "@" + r.version, "is signed; its findings stay as signed");
  if (!isStatus(status))
    throw core::Error("", "finding " + id, "'" + status + "' is not a status (open, accepted, fixed, noted)");
  if (status == "noted" && note.empty())
    throw core::Error("", "finding " + id, "a finding is noted with a note saying what was seen");
  for (Finding& f : r.findings)
    if (f.id == id) {
      f.status = status;
      f.note = note;
      return;
    }
  throw core::Error("", "finding " + id, "no such finding in the review of " + r.map_id + "@" + r.version);
}

void sign(Review& r, SignOff s, const std::string& mapSha256) {
  const std::string what = "review of " + r.map_id + "@" + r.version;
  if (r.signoff) throw core::Error("", what, "is signed already (by " + r.signoff->name + ", " + r.signoff->time + ")");
  if (s.name.empty()) throw core::Error("", what, "a sign-off needs the reviewer's name");
  if (s.statement.empty()) throw core::Error("", what, "a sign-off needs a statement");
  if (mapSha256 != r.map_sha256)
    throw core::Error("", what, "the map changed since it was reviewed (its hash is not the reviewed one)");
  const auto blocking = r.openBlocking();
  if (!blocking.empty()) {
    std::string ids;
    for (const Finding* f : blocking) ids += (ids.empty() ? "" : ", ") + f->id + " (" + f->kind + ")";
    throw core::Error("", what, "cannot be signed while blocking findings are open: " + ids);
  }
  if (s.time.empty()) s.time = core::utcNow();
  s.map_sha256 = mapSha256;
  r.signoff = std::move(s);
}

std::string reviewJson(const Review& r) {
  json j = core::reportHeader("adit-review", 1);
  j["map"] = r.map_id;
  j["version"] = r.version;
  j["map_sha256"] = r.map_sha256;
  j["created"] = r.created;
  j["findings_run"] = r.findings_run;
  j["state"] = r.state();
  j["findings"] = json::array();
  for (const Finding& f : r.findings) {
    json poly = json::array();
    for (const Eigen::Vector2d& p : f.polygon) poly.push_back({p.x(), p.y()});
    j["findings"].push_back({{"id", f.id},
                             {"kind", f.kind},
                             {"severity", f.severity},
                             {"polygon", poly},
                             {"bbox", {{"x_min", f.x_min}, {"y_min", f.y_min}, {"x_max", f.x_max}, {"y_max", f.y_max}}},
                             {"summary", f.summary},
                             {"evidence", f.evidence},
                             {"status", f.status},
                             {"note", f.note}});
  }
  j["signoff"] = nullptr;
  if (r.signoff)
    j["signoff"] = {{"name", r.signoff->name},
                    {"role", r.signoff->role},
                    {"time", r.signoff->time},
                    {"statement", r.signoff->statement},
                    {"map_sha256", r.signoff->map_sha256}};
  return j.dump();
}

Review reviewFromJson(const std::string& body, const std::string& where) {
  json j = core::parseJsonText(body, where);
  core::checkReportHeader(j, "adit-review", 1, where);
  Review r;
  r.map_id = text(j, "map", where);
  r.version = text(j, "version", where);
  r.map_sha256 = text(j, "map_sha256", where);
  r.created = text(j, "created", where);
  r.findings_run = j.value("findings_run", "");
  if (!j.contains("findings") || !j["findings"].is_array())
    throw core::Error(where, "key 'findings'", "expected a list");
  for (std::size_t i = 0; i < j["findings"].size(); ++i) {
    const json& o = j["findings"][i];
    const std::string w = where + ": findings[" + std::to_string(i) + "]";
    if (!o.is_object()) throw core::Error(w, "", "expected an object");
    Finding f;
    f.id = text(o, "id", w), f.kind = text(o, "kind", w), f.severity = text(o, "severity", w);
    f.summary = text(o, "summary", w), f.status = text(o, "status", w), f.note = text(o, "note", w);
    if (!isSeverity(f.severity)) throw core::Error(w, "key 'severity'", "'" + f.severity + "' is not a severity");
    if (!isStatus(f.status)) throw core::Error(w, "key 'status'", "'" + f.status + "' is not a status");
    if (!o.contains("polygon") || !o["polygon"].is_array()) throw core::Error(w, "key 'polygon'", "expected a list");
    for (const json& p : o["polygon"]) {
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
        throw core::Error(w, "key 'polygon'", "expected [x, y] points");
      f.polygon.emplace_back(p[0].get<double>(), p[1].get<double>());
    }
    if (!o.contains("bbox") || !o["bbox"].is_object()) throw core::Error(w, "key 'bbox'", "expected an object");
    const json& b = o["bbox"];
    f.x_min = number(b, "x_min", w), f.y_min = number(b, "y_min", w);
    f.x_max = number(b, "x_max", w), f.y_max = number(b, "y_max", w);
    if (o.contains("evidence") && o["evidence"].is_object())
      for (const auto& [k, v] : o["evidence"].items())
        if (v.is_number()) f.evidence[k] = v.get<double>();
    r.findings.push_back(std::move(f));
  }
  if (j.contains("signoff") && j["signoff"].is_object()) {
    const json& s = j["signoff"];
    r.signoff = SignOff{text(s, "name", where), text(s, "role", where), text(s, "time", where),
                        text(s, "statement", where), text(s, "map_sha256", where)};
  }
  return r;
}

std::string reviewMarkdown(const Review& r) {
  std::string out = fmt::format("# Review of {}@{}\n\n* map sha256: `{}`\n* state: {}\n\n", r.map_id, r.version,
                                r.map_sha256, r.state());
  if (r.findings.empty()) {
    out += "No automatic findings.\n";
  } else {
    core::MarkdownTable t({{"id"}, {"kind"}, {"severity"}, {"where [m]"}, {"what"}, {"status"}, {"note"}});
    for (const Finding& f : r.findings)
      t.row({f.id, f.kind, f.severity,
             fmt::format("({:.1f}, {:.1f}) - ({:.1f}, {:.1f})", f.x_min, f.y_min, f.x_max, f.y_max), f.summary,
             f.status, f.note});
    out += t.str();
  }
  if (r.signoff)
    out += fmt::format("\n## Sign-off\n\n{} ({}), {}: {}\n", r.signoff->name, r.signoff->role, r.signoff->time,
                       r.signoff->statement);
  else
    out += "\nNot signed.\n";
  return out;
}

}  // namespace adit::review
