#include "engine/project/project_json.hpp"

#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"

namespace adit::project {
namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  const json& member(const json& obj, const char* key, const std::string& path, json::value_t type) const {
    const std::string where = "key '" + path + key + "'";
    if (!obj.contains(key)) throw core::Error(file_, where, "missing");
    const json& v = obj.at(key);
    const bool ok = type == json::value_t::number_integer ? v.is_number_integer() : v.type() == type;
    if (!ok) throw core::Error(file_, where, std::string("expected ") + typeName(type) + ", found " + v.type_name());
    return v;
  }
  std::string text(const json& obj, const char* key, const std::string& path = "") const {
    return member(obj, key, path, json::value_t::string).get<std::string>();
  }
  std::vector<std::string> texts(const json& obj, const char* key, const std::string& path) const {
    std::vector<std::string> out;
    const json& a = member(obj, key, path, json::value_t::array);
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!a[i].is_string())
        throw core::Error(file_, "key '" + path + key + "[" + std::to_string(i) + "]'", "expected a string");
      out.push_back(a[i].get<std::string>());
    }
    return out;
  }
  const std::string& file() const { return file_; }

 private:
  static const char* typeName(json::value_t t) {
    switch (t) {
      case json::value_t::string: return "a string";
      case json::value_t::array: return "an array";
      case json::value_t::object: return "an object";
      case json::value_t::number_integer: return "an integer";
      default: return "a value";
    }
  }
  std::string file_;
};

}  // namespace

RunStatus runStatusOf(const std::string& s, const std::string& file, const std::string& key) {
  for (RunStatus r :
       {RunStatus::Running, RunStatus::Succeeded, RunStatus::Failed, RunStatus::Cancelled, RunStatus::Interrupted})
    if (s == toString(r)) return r;
  throw core::Error(file, "key '" + key + "'", "unknown run status '" + s + "'");
}

std::string ProjectJson::write(const Project& p) {
  json j;
  j["format"] = "adit-project";
  j["format_version"] = kProjectFormatVersion;
  j["name"] = p.name_;
  j["created"] = p.created_;
  j["logs"] = json::array();
  for (const LogEntry& l : p.logs_) j["logs"].push_back({{"path", l.path}, {"added", l.added}});
  j["runs"] = json::array();
  for (const RunRecord& r : p.runs_)
    j["runs"].push_back({{"id", r.id},
                         {"step", r.step},
                         {"params", r.params},
                         {"inputs", r.inputs},
                         {"output", r.output},
                         {"started", r.started},
                         {"finished", r.finished},
                         {"status", toString(r.status)},
                         {"error", r.error}});
  return j.dump(2) + "\n";
}

void ProjectJson::read(Project& p, const std::string& text, const std::string& file) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw core::Error(file, "byte " + std::to_string(e.byte), "not valid JSON");
  }
  if (!j.is_object()) throw core::Error(file, "", "not an Adit project (expected a JSON object)");
  const Reader r(file);
  if (r.text(j, "format") != "adit-project") throw core::Error(file, "key 'format'", "not an Adit project file");
  const int version = r.member(j, "format_version", "", json::value_t::number_integer).get<int>();
  if (version > kProjectFormatVersion || version < 1)
    throw core::Error(file, "key 'format_version'",
                      "format version " + std::to_string(version) +
                          " is not supported (this Adit reads versions 1 to " + std::to_string(kProjectFormatVersion) +
                          "; a newer Adit wrote it)");
  p.name_ = r.text(j, "name");
  p.created_ = r.text(j, "created");
  const json& logs = r.member(j, "logs", "", json::value_t::array);
  for (std::size_t i = 0; i < logs.size(); ++i) {
    const std::string path = "logs[" + std::to_string(i) + "].";
    if (!logs[i].is_object()) throw core::Error(file, "key 'logs[" + std::to_string(i) + "]'", "expected an object");
    p.logs_.push_back({r.text(logs[i], "path", path), r.text(logs[i], "added", path)});
  }
  const json& runs = r.member(j, "runs", "", json::value_t::array);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string path = "runs[" + std::to_string(i) + "].";
    const json& o = runs[i];
    if (!o.is_object()) throw core::Error(file, "key 'runs[" + std::to_string(i) + "]'", "expected an object");
    RunRecord run;
    run.id = r.text(o, "id", path);
    run.step = r.text(o, "step", path);
    run.params = r.text(o, "params", path);
    run.inputs = r.texts(o, "inputs", path);
    run.output = r.text(o, "output", path);
    run.started = r.text(o, "started", path);
    run.finished = r.text(o, "finished", path);
    run.status = runStatusOf(r.text(o, "status", path), file, path + "status");
    run.error = r.text(o, "error", path);
    p.runs_.push_back(std::move(run));
  }
}

}  // namespace adit::project
