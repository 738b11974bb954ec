#include "engine/pipeline/recipe.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/project/step_registry.hpp"

namespace adit::pipeline {
namespace fs = std::filesystem;
namespace {

std::string lineOf(const YAML::Node& n) { return "line " + std::to_string(n.Mark().line + 1); }

bool plainName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

/// Reads a recipe, remembering its text for error lines and parameter slices.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {
    text_ = core::readFile(file_);
    std::size_t start = 0;
    while (start <= text_.size()) {
      const std::size_t end = text_.find('\n', start);
      lines_.push_back(text_.substr(start, end == std::string::npos ? std::string::npos : end - start));
      if (end == std::string::npos) break;
      start = end + 1;
    }
    try {
      root_ = YAML::Load(text_);
    } catch (const YAML::Exception& e) {
      throw core::Error(file_, "line " + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
    }
  }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& reason) const {
    throw core::Error(file_, lineOf(at), reason);
  }

  const YAML::Node& root() const { return root_; }

  /// A mapping's key as a name; a list, a mapping or null as a key ('? [a, b]' makes one) is
  /// refused naming its line (yaml-cpp's conversion would escape as an internal error).
  std::string key(const YAML::Node& k, const std::string& where) const {
    if (!k.IsScalar()) fail(k, "a key in '" + (where.empty() ? std::string("the recipe") : where) + "' is not a name");
    return k.as<std::string>();
  }

  /// The mapping's keys must be among `allowed`.
  void onlyKeys(const YAML::Node& map, const std::string& where, std::initializer_list<const char*> allowed) const {
    for (const auto& kv : map) {
      const std::string k = key(kv.first, where);
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return k == a; })) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(kv.first, "unknown key '" + where + k + "' (known: " + list + ")");
      }
    }
  }

  std::string text(const YAML::Node& map, const char* key, const std::string& where, bool required) const {
    const YAML::Node n = map[key];
    if (!n) {
      if (required) fail(map, "'" + where + key + "' is missing");
      return "";
    }
    if (!n.IsScalar()) fail(n, "'" + where + key + "' must be a text");
    return n.as<std::string>();
  }

  bool flag(const YAML::Node& map, const char* key, const std::string& where) const {
    const YAML::Node n = map[key];
    if (!n) return false;
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, "'" + where + key + "' must be true or false");
    }
  }

  /// A path relative to the recipe's folder, made absolute; it must exist.
  std::string existingPath(const YAML::Node& map, const char* key, const std::string& where) const {
    const std::string given = text(map, key, where, true);
    const fs::path p = fs::path(given).is_absolute() ? fs::path(given) : fs::path(file_).parent_path() / given;
    std::error_code ec;
    if (!fs::exists(p, ec))
      fail(map[key], "'" + where + key + "': " + p.lexically_normal().string() + " does not exist");
    return fs::weakly_canonical(p).string();
  }

  /// The recipe's own text of a value (a block or flow mapping under `key`), with its lines
  /// where they are in the file, so that the parameter reader's messages name recipe lines.
  std::string sourceOf(const YAML::Node& keyNode, const YAML::Node& value) const {
    const int keyLine = keyNode.Mark().line, keyColumn = keyNode.Mark().column;
    const int line = value.Mark().line, column = value.Mark().column;
    std::string out(static_cast<std::size_t>(line), '\n');
    out += std::string(static_cast<std::size_t>(column), ' ') +
           lines_[static_cast<std::size_t>(line)].substr(static_cast<std::size_t>(column)) + "\n";
    for (std::size_t i = static_cast<std::size_t>(std::max(line, keyLine)) + 1; i < lines_.size(); ++i) {
      const std::string& l = lines_[i];
      const std::size_t indent = l.find_first_not_of(' ');
      if (indent != std::string::npos && l[indent] != '#' && static_cast<int>(indent) <= keyColumn) break;
      out += l + "\n";
    }
    return out;
  }

 private:
  std::string file_, text_;
  std::vector<std::string> lines_;
  YAML::Node root_;
};

/// Checks that a reference names a log or an earlier task.
void checkReference(const Reader& r, const Recipe& recipe, const YAML::Node& at, const std::string& value,
                    const std::string& where) {
  const auto [name, rest] = splitReference(value);
  if (name.empty()) return;
  if (name == "project") {
    if (rest.empty()) r.fail(at, where + ": '$project' needs a file inside the project ($project/FILE)");
    return;
  }
  if (recipe.log(name) || recipe.task(name)) return;
  r.fail(at, where + ": '$" + name + "' is neither a log of the recipe nor an earlier task");
}

RecipeLog readLog(const Reader& r, const std::string& name, const YAML::Node& n) {
  const std::string where = "logs." + name + ".";
  if (!plainName(name) || name == "project") r.fail(n, "log name '" + name + "' is not a plain name");
  if (!n.IsMap()) r.fail(n, "'logs." + name + "' must be a mapping: {scenario: FILE}, {bag: FILE} or {folder: DIR}");
  r.onlyKeys(n, where, {"scenario", "bag", "folder"});
  if (n.size() != 1) r.fail(n, "'logs." + name + "' needs exactly one of scenario, bag, folder");
  RecipeLog log;
  log.name = name;
  log.line = n.Mark().line + 1;
  const std::string kind = n.begin()->first.as<std::string>();
  log.kind = kind == "scenario" ? RecipeLog::Kind::Scenario
             : kind == "bag"    ? RecipeLog::Kind::Bag
                                : RecipeLog::Kind::Folder;
  log.path = r.existingPath(n, kind.c_str(), where);
  return log;
}

void readStepTask(const Reader& r, const Recipe& recipe, const YAML::Node& n, RecipeTask& t) {
  const std::string where = "tasks." + t.id + ".";
  r.onlyKeys(n, where, {"id", "step", "inputs", "params", "params_file", "map_id"});
  t.kind = RecipeTask::Kind::Step;
  t.step = r.text(n, "step", where, true);
  const project::Step* step = project::findStep(t.step);
  if (!step) {
    std::string known;
    for (const project::Step& s : project::steps()) known += (known.empty() ? "" : ", ") + s.name;
    r.fail(n["step"], "'" + where + "step': unknown step '" + t.step + "' (known: " + known + ")");
  }
  if (const YAML::Node in = n["inputs"]) {
    if (!in.IsMap()) r.fail(in, "'" + where + "inputs' must be a mapping of input name to value");
    for (const auto& kv : in) {
      const std::string name = r.key(kv.first, where + "inputs");
      if (!step->input(name)) {
        std::string known;
        for (const project::StepInput& i : step->inputs) known += (known.empty() ? "" : ", ") + i.name;
        r.fail(kv.first,
               "'" + where + "inputs." + name + "': " + t.step + " has no input '" + name + "' (known: " + known + ")");
      }
      if (!kv.second.IsScalar()) r.fail(kv.second, "'" + where + "inputs." + name + "' must be a text");
      const std::string value = kv.second.as<std::string>();
      checkReference(r, recipe, kv.second, value, where + "inputs." + name);
      t.inputs.emplace_back(name, value);
    }
  }
  const auto given = [&](const std::string& name) {
    return std::any_of(t.inputs.begin(), t.inputs.end(), [&](const auto& p) { return p.first == name; });
  };
  for (const project::StepInput& i : step->inputs)
    if (i.required && !given(i.name)) r.fail(n, "'" + where + "inputs." + i.name + "' is missing (" + i.help + ")");
  // A merge's base defaults to the map's current version elsewhere; in a recipe that would
  // change as the recipe runs (and a second run would merge the update again).
  for (const project::StepOutput& o : step->outputs)
    if (!o.parent_input.empty() && !given(o.parent_input))
      r.fail(n, "'" + where + "inputs." + o.parent_input + "' is missing: name the version it follows (for example $" +
                    "TASK/map.yaml); a recipe does not take the map's current version, which changes as it runs");
  // The parameters are checked now, against the step's own reader, so a typo stops the
  // recipe before anything runs.
  auto params = step->makeParams();
  if (n["params_file"]) {
    t.params_file = r.existingPath(n, "params_file", where);
    params->loadYaml(core::readFile(t.params_file), t.params_file);
  }
  for (const auto& kv : n) {
    if (r.key(kv.first, where) != "params") continue;
    if (!kv.second.IsMap()) r.fail(kv.second, "'" + where + "params' must be a mapping of parameter keys");
    t.params_line = kv.second.Mark().line + 1;
    t.params_yaml = r.sourceOf(kv.first, kv.second);
    params->overlayYaml(t.params_yaml, recipe.file);
  }
  t.map_id = r.text(n, "map_id", where, false);
  if (!t.map_id.empty()) {
    if (!plainName(t.map_id)) r.fail(n["map_id"], "'" + where + "map_id' is not a plain name");
    if (std::none_of(step->outputs.begin(), step->outputs.end(),
                     [](const project::StepOutput& o) { return !o.map_operation.empty(); }))
      r.fail(n["map_id"], "'" + where + "map_id': " + t.step + " makes no map version");
  }
}

void readActionTask(const Reader& r, const Recipe& recipe, const YAML::Node& n, RecipeTask& t,
                    const std::string& kind) {
  const std::string where = "tasks." + t.id + ".";
  r.onlyKeys(n, where, {"id", kind.c_str()});
  const YAML::Node a = n[kind];
  if (!a.IsMap()) r.fail(a, "'" + where + kind + "' must be a mapping");
  const std::string w = where + kind + ".";
  if (kind == "review") {
    t.kind = RecipeTask::Kind::Review;
    r.onlyKeys(a, w, {"map", "sign"});
    if (const YAML::Node s = a["sign"]) {
      if (!s.IsMap()) r.fail(s, "'" + w + "sign' must be a mapping {name, role, statement}");
      r.onlyKeys(s, w + "sign.", {"name", "role", "statement"});
      t.sign = true;
      t.signoff = {r.text(s, "name", w + "sign.", true), r.text(s, "role", w + "sign.", true),
                   r.text(s, "statement", w + "sign.", true)};
    }
  } else if (kind == "zones") {
    t.kind = RecipeTask::Kind::Zones;
    r.onlyKeys(a, w, {"map", "file"});
    t.zones_file = r.existingPath(a, "file", w);
  } else {
    t.kind = RecipeTask::Kind::Bundle;
    r.onlyKeys(a, w, {"map", "key", "demo_key", "force", "cloud", "amcl_params"});
    t.key = r.text(a, "key", w, true);
    t.demo_key = r.flag(a, "demo_key", w);
    t.force = r.flag(a, "force", w);
    t.cloud = r.text(a, "cloud", w, false);
    if (!t.cloud.empty()) checkReference(r, recipe, a["cloud"], t.cloud, w + "cloud");
    if (a["amcl_params"]) t.amcl_params = r.existingPath(a, "amcl_params", w);
    if (t.demo_key && !plainName(t.key)) r.fail(a["key"], "'" + w + "key': a demo key needs a plain name");
  }
  t.map = r.text(a, "map", w, true);
  if (kind == "zones" && !plainName(t.map)) r.fail(a["map"], "'" + w + "map': expected a map id");
  checkReference(r, recipe, a["map"], t.map, w + "map");
}

}  // namespace

const RecipeLog* Recipe::log(const std::string& n) const {
  for (const RecipeLog& l : logs)
    if (l.name == n) return &l;
  return nullptr;
}

const RecipeTask* Recipe::task(const std::string& id) const {
  for (const RecipeTask& t : tasks)
    if (t.id == id) return &t;
  return nullptr;
}

std::string taskWhat(const RecipeTask& t) {
  switch (t.kind) {
    case RecipeTask::Kind::Step: return t.step;
    case RecipeTask::Kind::Review: return "review";
    case RecipeTask::Kind::Zones: return "zones";
    case RecipeTask::Kind::Bundle: return "bundle";
  }
  return "";
}

std::pair<std::string, std::string> splitReference(const std::string& text) {
  if (text.size() < 2 || text[0] != '$') return {"", ""};
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return {text.substr(1), ""};
  return {text.substr(1, slash - 1), text.substr(slash + 1)};
}

Recipe loadRecipe(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw core::Error(path, "", "no such recipe file");
  Recipe recipe;
  recipe.file = fs::weakly_canonical(path).string();
  recipe.dir = fs::path(recipe.file).parent_path().string();
  const Reader r(recipe.file);
  const YAML::Node& root = r.root();
  if (!root.IsMap()) throw core::Error(recipe.file, "", "a recipe is a mapping with name, logs and tasks");
  r.onlyKeys(root, "", {"name", "description", "logs", "tasks"});
  recipe.name = r.text(root, "name", "", true);
  if (!plainName(recipe.name)) r.fail(root["name"], "'name' must be a plain name (letters, digits, - _ .)");
  recipe.description = r.text(root, "description", "", false);
  if (const YAML::Node logs = root["logs"]) {
    if (!logs.IsMap()) r.fail(logs, "'logs' must be a mapping of log name to {scenario|bag|folder: PATH}");
    for (const auto& kv : logs) recipe.logs.push_back(readLog(r, r.key(kv.first, "logs"), kv.second));
  }
  const YAML::Node tasks = root["tasks"];
  if (!tasks || !tasks.IsSequence() || tasks.size() == 0) r.fail(root, "'tasks' must be a non-empty list");
  for (const YAML::Node& n : tasks) {
    if (!n.IsMap()) r.fail(n, "a task must be a mapping with an id");
    RecipeTask t;
    t.id = r.text(n, "id", "tasks[].", true);
    t.line = n.Mark().line + 1;
    if (!plainName(t.id) || t.id == "project") r.fail(n["id"], "task id '" + t.id + "' is not a plain name");
    if (recipe.task(t.id) || recipe.log(t.id)) r.fail(n["id"], "task id '" + t.id + "' is used twice");
    int kinds = 0;
    std::string kind;
    for (const char* k : {"step", "review", "zones", "bundle"})
      if (n[k]) ++kinds, kind = k;
    if (kinds != 1) r.fail(n, "task '" + t.id + "' needs exactly one of step, review, zones, bundle");
    if (kind == "step")
      readStepTask(r, recipe, n, t);
    else
      readActionTask(r, recipe, n, t, kind);
    recipe.tasks.push_back(std::move(t));
  }
  return recipe;
}

}  // namespace adit::pipeline
