#include "engine/project/project_json.hpp"

#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"
#include "engine/core/json_text.hpp"
#include "engine/core/report_header.hpp"
#include "engine/project/step_registry.hpp"

namespace adit::project {
namespace {

using nlohmann::json;

// Typed access to project.json that names the file and the key of whatever is wrong.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  const json& member(const json& obj, const char* key, const std::string& path, json::value_t type) const {
    const std::string where = "key '" + path + key + "'";
    if (!obj.contains(key)) throw core::Error(file_, where, "missing");
    const json& v = obj.at(key);
    const bool ok = type == json::value_t::number_integer ? v.is_number_integer()
                    : type == json::value_t::number_float ? v.is_number()
                                                          : v.type() == type;
    if (!ok) throw core::Error(file_, where, std::string("expected ") + typeName(type) + ", found " + v.type_name());
    return v;
  }
  std::string text(const json& obj, const char* key, const std::string& path = "") const {
    return member(obj, key, path, json::value_t::string).get<std::string>();
  }
  const json& array(const json& obj, const char* key, const std::string& path = "") const {
    return member(obj, key, path, json::value_t::array);
  }
  /// The i-th element of an array, which must be an object.
  const json& object(const json& a, std::size_t i, const std::string& path) const {
    if (!a[i].is_object())
      throw core::Error(file_, "key '" + path + "[" + std::to_string(i) + "]'", "expected an object");
    return a[i];
  }
  const std::string& file() const { return file_; }

 private:
  static const char* typeName(json::value_t t) {
    switch (t) {
      case json::value_t::string: return "a string";
      case json::value_t::array: return "an array";
      case json::value_t::object: return "an object";
      case json::value_t::number_integer: return "an integer";
      case json::value_t::number_float: return "a number";
      default: return "a value";
    }
  }
  std::string file_;
};

std::string at(const std::string& key, std::size_t i) { return key + "[" + std::to_string(i) + "]."; }

// Format 1 (before map versions and hashes) recorded a run's inputs as paths in the
// order of the step's inputs then, which is the order of their names now.
std::vector<RunInput> inputsOfVersion1(const Reader& r, const json& o, const std::string& path,
                                       const std::string& step) {
  std::vector<RunInput> out;
  const json& a = r.array(o, "inputs", path);
  const Step* s = findStep(step);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_string())
      throw core::Error(r.file(), "key '" + path + "inputs[" + std::to_string(i) + "]'", "expected a string");
    const std::string name = s && i < s->inputs.size() ? s->inputs[i].name : "input" + std::to_string(i + 1);
    out.push_back({name, a[i].get<std::string>(), ""});
  }
  return out;
}

}  // namespace

RunStatus runStatusOf(const std::string& s, const std::string& file, const std::string& key) {
  for (RunStatus r :
       {RunStatus::Running, RunStatus::Succeeded, RunStatus::Failed, RunStatus::Cancelled, RunStatus::Interrupted})
    if (s == toString(r)) return r;
  throw core::Error(file, "key '" + key + "'", "unknown run status '" + s + "'");
}

std::string ProjectJson::write(const Project& p) {
  json j = core::reportHeader("adit-project", kProjectFormatVersion);
  j["created"] = p.created_;  // the project's creation, not this file's
  j["name"] = p.name_;
  j["logs"] = json::array();
  for (const LogEntry& l : p.logs_)
    j["logs"].push_back({{"path", l.path}, {"size", l.size}, {"sha256", l.sha256}, {"added", l.added}});
  j["runs"] = json::array();
  for (const RunRecord& r : p.runs_) {
    json inputs = json::array(), outputs = json::array();
    for (const RunInput& in : r.inputs)
      inputs.push_back({{"name", in.name}, {"value", in.value}, {"sha256", in.sha256}});
    for (const RunOutput& o : r.outputs)
      outputs.push_back({{"path", o.path}, {"kind", toString(o.kind)}, {"sha256", o.sha256}});
    j["runs"].push_back({{"id", r.id},
                         {"step", r.step},
                         {"params", r.params},
                         {"inputs", inputs},
                         {"output", r.output},
                         {"outputs", outputs},
                         {"tool", r.tool},
                         {"started", r.started},
                         {"finished", r.finished},
                         {"duration_s", r.duration_s},
                         {"status", toString(r.status)},
                         {"error", r.error},
                         {"summary", r.summary}});
  }
  j["maps"] = json::array();
  for (const MapRecord& m : p.maps_) {
    json versions = json::array();
    for (const MapVersion& v : m.versions)
      versions.push_back({{"id", v.id},
                          {"operation", v.operation},
                          {"parent", v.parent},
                          {"path", v.path},
                          {"sha256", v.sha256},
                          {"run", v.run},
                          {"created", v.created},
                          {"details", json::parse(v.details.empty() ? "{}" : v.details)}});
    j["maps"].push_back({{"id", m.id}, {"kind", toString(m.kind)}, {"versions", versions}});
  }
  j["reviews"] = json::array();
  for (const review::Review& r : p.reviews_) j["reviews"].push_back(json::parse(review::reviewJson(r)));
  j["zones"] = json::array();
  for (const ZoneSetRecord& z : p.zones_) {
    json versions = json::array();
    for (const ZoneSetVersion& v : z.versions)
      versions.push_back({{"id", v.id}, {"created", v.created}, {"set", json::parse(v.json)}});
    j["zones"].push_back({{"map", z.map_id}, {"versions", versions}});
  }
  j["bundles"] = json::array();
  for (const BundleRecord& b : p.bundles_) {
    json o = {{"file", b.file},     {"sha256", b.sha256},   {"map", b.map_id},   {"version", b.version},
              {"key_id", b.key_id}, {"created", b.created}, {"forced", b.forced}};
    if (b.forced) o["force_reason"] = b.force_reason;
    j["bundles"].push_back(std::move(o));
  }
  return j.dump(2) + "\n";
}

int ProjectJson::read(Project& p, const std::string& text, const std::string& file) {
  json j = core::parseJsonText(text, file);
  if (!j.is_object()) throw core::Error(file, "", "not an Adit project (expected a JSON object)");
  const Reader r(file);
  if (r.text(j, "format") != "adit-project") throw core::Error(file, "key 'format'", "not an Adit project file");
  const int version = core::checkReportHeader(j, "adit-project", kProjectFormatVersion, file);
  p.name_ = r.text(j, "name");
  p.created_ = r.text(j, "created");
  const json& logs = r.array(j, "logs");
  for (std::size_t i = 0; i < logs.size(); ++i) {
    const std::string path = at("logs", i);
    const json& o = r.object(logs, i, "logs");
    LogEntry l;
    l.path = r.text(o, "path", path);
    l.added = r.text(o, "added", path);
    if (version >= 2) {
      l.size = r.member(o, "size", path, json::value_t::number_integer).get<std::uint64_t>();
      l.sha256 = r.text(o, "sha256", path);
    }
    p.logs_.push_back(std::move(l));
  }
  const json& runs = r.array(j, "runs");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string path = at("runs", i);
    const json& o = r.object(runs, i, "runs");
    RunRecord run;
    run.id = r.text(o, "id", path);
    run.step = r.text(o, "step", path);
    run.params = r.text(o, "params", path);
    run.output = r.text(o, "output", path);
    run.started = r.text(o, "started", path);
    run.finished = r.text(o, "finished", path);
    run.status = runStatusOf(r.text(o, "status", path), file, path + "status");
    run.error = r.text(o, "error", path);
    if (version == 1) {
      run.inputs = inputsOfVersion1(r, o, path, run.step);
      run.tool = "adit (project format 1)";
    } else {
      const json& ins = r.array(o, "inputs", path);
      for (std::size_t k = 0; k < ins.size(); ++k) {
        const std::string ip = path + at("inputs", k);
        const json& in = r.object(ins, k, path + "inputs");
        run.inputs.push_back({r.text(in, "name", ip), r.text(in, "value", ip), r.text(in, "sha256", ip)});
      }
      const json& outs = r.array(o, "outputs", path);
      for (std::size_t k = 0; k < outs.size(); ++k) {
        const std::string op = path + at("outputs", k);
        const json& out = r.object(outs, k, path + "outputs");
        run.outputs.push_back(
            {r.text(out, "path", op), artifactKindNamed(r.text(out, "kind", op)), r.text(out, "sha256", op)});
      }
      run.tool = r.text(o, "tool", path);
      run.duration_s = r.member(o, "duration_s", path, json::value_t::number_float).get<double>();
      run.summary = r.text(o, "summary", path);
    }
    p.runs_.push_back(std::move(run));
  }
  if (version >= 2) {
    const json& maps = r.array(j, "maps");
    for (std::size_t i = 0; i < maps.size(); ++i) {
      const std::string path = at("maps", i);
      const json& o = r.object(maps, i, "maps");
      MapRecord m;
      m.id = r.text(o, "id", path);
      m.kind = artifactKindNamed(r.text(o, "kind", path));
      const json& vs = r.array(o, "versions", path);
      for (std::size_t k = 0; k < vs.size(); ++k) {
        const std::string vp = path + at("versions", k);
        const json& v = r.object(vs, k, path + "versions");
        m.versions.push_back({r.text(v, "id", vp), r.text(v, "operation", vp), r.text(v, "parent", vp),
                              r.text(v, "path", vp), r.text(v, "sha256", vp), r.text(v, "run", vp),
                              r.text(v, "created", vp), r.member(v, "details", vp, json::value_t::object).dump()});
      }
      if (m.versions.empty()) throw core::Error(file, "key '" + path + "versions'", "a map needs at least one version");
      p.maps_.push_back(std::move(m));
    }
    const json& reviews = r.array(j, "reviews");
    for (std::size_t i = 0; i < reviews.size(); ++i)
      p.reviews_.push_back(review::reviewFromJson(reviews[i].dump(), file + ": reviews[" + std::to_string(i) + "]"));
    // Zone sets came with the review and bundle layer: a file from before has none.
    const json zones = j.value("zones", json::array());
    if (!zones.is_array()) throw core::Error(file, "key 'zones'", "expected an array");
    for (std::size_t i = 0; i < zones.size(); ++i) {
      const std::string path = at("zones", i);
      const json& o = r.object(zones, i, "zones");
      ZoneSetRecord z;
      z.map_id = r.text(o, "map", path);
      const json& vs = r.array(o, "versions", path);
      for (std::size_t k = 0; k < vs.size(); ++k) {
        const std::string vp = path + at("versions", k);
        const json& v = r.object(vs, k, path + "versions");
        z.versions.push_back(
            {r.text(v, "id", vp), r.text(v, "created", vp), r.member(v, "set", vp, json::value_t::object).dump()});
      }
      p.zones_.push_back(std::move(z));
    }
    const json& bundles = r.array(j, "bundles");
    for (std::size_t i = 0; i < bundles.size(); ++i) {
      const std::string path = at("bundles", i);
      const json& o = r.object(bundles, i, "bundles");
      BundleRecord b;
      b.file = r.text(o, "file", path), b.sha256 = r.text(o, "sha256", path), b.map_id = r.text(o, "map", path);
      b.version = r.text(o, "version", path), b.key_id = r.text(o, "key_id", path),
      b.created = r.text(o, "created", path);
      b.forced = r.member(o, "forced", path, json::value_t::boolean).get<bool>();
      if (o.contains("force_reason")) b.force_reason = r.text(o, "force_reason", path);
      p.bundles_.push_back(std::move(b));
    }
  }
  return version;
}

}  // namespace adit::project
