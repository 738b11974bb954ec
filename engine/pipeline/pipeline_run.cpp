#include "engine/pipeline/pipeline_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "engine/bundle/keys.hpp"
#include "engine/bundle/zones.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/report_header.hpp"
#include "engine/core/utc_time.hpp"
#include "engine/project/map_workflow.hpp"
#include "engine/project/run_step.hpp"
#include "engine/project/simulate_step.hpp"
#include "engine/project/step_registry.hpp"
#include "engine/review/review.hpp"
#include "engine/sim/simulation_cache.hpp"

namespace adit::pipeline {
namespace fs = std::filesystem;
using nlohmann::json;
using project::ArtifactKind;

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

bool accepts(const project::StepInput& in, ArtifactKind k) {
  return std::find(in.kinds.begin(), in.kinds.end(), k) != in.kinds.end();
}

/// One run of a recipe: the logs as they are made available, the tasks' outcomes so far.
class Runner {
 public:
  Runner(project::Project& p, const Recipe& r, const PipelineOptions& o, const PipelineObserver& obs)
      : p_(p), recipe_(r), options_(o), observer_(obs) {
    result_.recipe = r.file;
    result_.state_file = pipelineStateFile(p, r.name);
    result_.started = core::utcNow();
    for (const RecipeTask& t : r.tasks)
      result_.tasks.push_back({t.id, taskWhat(t), TaskStatus::NotReached, "", "", "", 0});
  }

  PipelineResult run() {
    // The logs first: a scenario that cannot be simulated stops the recipe before any task.
    for (const RecipeLog& log : recipe_.logs) {
      try {
        makeAvailable(log);
      } catch (const std::exception& e) {
        for (TaskOutcome& o : result_.tasks) o.message = "not reached: log " + log.name + " failed: " + e.what();
        result_.finished = core::utcNow();
        writeState();
        throw;
      }
    }
    for (std::size_t i = 0; i < recipe_.tasks.size(); ++i) {
      const RecipeTask& t = recipe_.tasks[i];
      TaskOutcome& out = result_.tasks[i];
      core::Progress progress;
      if (observer_.started) observer_.started(t, i, recipe_.tasks.size(), progress);
      const auto t0 = std::chrono::steady_clock::now();
      try {
        runTask(t, out, progress);
      } catch (const core::Cancelled&) {
        out.status = TaskStatus::Cancelled, out.message = "cancelled";
      } catch (const core::Error& e) {
        out.status = TaskStatus::Failed, out.message = e.what();
      } catch (const std::exception& e) {
        out.status = TaskStatus::Failed, out.message = std::string("internal error: ") + e.what();
      }
      if (out.status != TaskStatus::Skipped) out.seconds = secondsSince(t0);
      result_.finished = core::utcNow();
      writeState();
      if (observer_.finished) observer_.finished(out);
      if (out.status == TaskStatus::Failed || out.status == TaskStatus::Cancelled) break;
    }
    return result_;
  }

 private:
  bool forced(const RecipeTask& t) const {
    return std::any_of(options_.force.begin(), options_.force.end(),
                       [&](const std::string& f) { return f == t.id || f == taskWhat(t); });
  }

  const TaskOutcome& outcomeOf(const std::string& id) const {
    for (const TaskOutcome& o : result_.tasks)
      if (o.id == id) return o;
    throw core::Error(recipe_.file, "task '" + id + "'", "unknown task");
  }

  /// The log's folder, simulating a scenario into the cache unless it is there.
  void makeAvailable(const RecipeLog& log) {
    LogOutcome out;
    out.name = log.name;
    core::Progress progress;
    if (observer_.log_started) observer_.log_started(log, progress);
    const auto t0 = std::chrono::steady_clock::now();
    switch (log.kind) {
      case RecipeLog::Kind::Bag: out.bag = log.path, out.folder = fs::path(log.path).parent_path().string(); break;
      case RecipeLog::Kind::Folder: out.folder = log.path, out.bag = log.path + "/log.bag"; break;
      case RecipeLog::Kind::Scenario: {
        auto params = project::stepNamed("simulate").makeParams();
        params->loadYaml(core::readFile(log.path), log.path);
        const sim::Scenario s = dynamic_cast<const project::SimulateParams&>(*params).resolved();
        const std::string cache = options_.cache_dir.empty() ? p_.folder() + "/simulated" : options_.cache_dir;
        std::error_code ec;
        out.simulated = !fs::exists(cache + "/" + sim::cacheKey(s), ec);
        out.folder = sim::cachedSimulation(s, cache, progress);
        out.bag = out.folder + "/log.bag";
        break;
      }
    }
    progress.finish();
    out.seconds = secondsSince(t0);
    result_.logs.push_back(out);
    if (observer_.log_finished) observer_.log_finished(out);
  }

  const LogOutcome& logFolder(const RecipeLog& log) const {
    for (const LogOutcome& l : result_.logs)
      if (l.name == log.name) return l;
    throw core::Error(recipe_.file, "log " + log.name, "is not available");
  }

  /// A task's input: a path or a value (see recipe.hpp).
  std::string resolveInput(const RecipeTask& t, const project::StepInput& in, const std::string& text) {
    const auto [name, rest] = splitReference(text);
    const std::string where = "task '" + t.id + "' input " + in.name;
    if (name.empty()) {
      if (!in.isFile() || fs::path(text).is_absolute()) return text;
      return (fs::path(recipe_.dir) / text).lexically_normal().string();
    }
    if (name == "project") return p_.folder() + "/" + rest;
    if (const RecipeLog* log = recipe_.log(name)) {
      const LogOutcome& l = logFolder(*log);
      if (!rest.empty()) return l.folder + "/" + rest;
      if (accepts(in, ArtifactKind::Log)) return l.bag;
      if (accepts(in, ArtifactKind::RunFolder)) return l.folder;
      throw core::Error(recipe_.file, where, "'$" + name + "' is a log; give one of its files ($" + name + "/FILE)");
    }
    const TaskOutcome& o = outcomeOf(name);
    if (o.output.empty()) throw core::Error(recipe_.file, where, "task '" + name + "' has no output");
    const std::string base = o.what == "bundle" ? o.output : p_.absolutePath(runOf(o).output);
    return rest.empty() ? base : base + "/" + rest;
  }

  const project::RunRecord& runOf(const TaskOutcome& o) const {
    const project::RunRecord* r = p_.run(o.run);
    if (!r) throw core::Error(recipe_.file, "task '" + o.id + "'", "made no run in the project");
    return *r;
  }

  /// A map reference of a review or bundle task: `$TASK` is the version that task made.
  std::pair<std::string, std::string> resolveMap(const RecipeTask& t, const std::string& ref) {
    const auto [name, rest] = splitReference(ref);
    if (name.empty()) return project::mapVersionRef(p_, ref, "");
    const TaskOutcome& o = outcomeOf(name);
    if (auto v = versionMadeBy(o.run)) return *v;
    throw core::Error(recipe_.file, "task '" + t.id + "' map", "task '" + name + "' made no map version");
  }

  /// The run of the project this task would repeat: same step, parameters and inputs (files
  /// by content hash), succeeded, its output still there, and its map in the task's map id.
  const project::RunRecord* sameRun(const project::Step& step, const std::string& paramsYaml,
                                    const project::StepInputs& inputs, const std::string& mapId) const {
    std::vector<std::string> files;
    const auto recorded = project::recordedInputs(step, inputs, &files);
    for (auto it = p_.runs().rbegin(); it != p_.runs().rend(); ++it) {
      const project::RunRecord& r = *it;
      if (r.step != step.name || r.status != project::RunStatus::Succeeded || r.params != paramsYaml) continue;
      if (r.inputs.size() != recorded.size()) continue;
      const bool same = std::all_of(recorded.begin(), recorded.end(), [&](const auto& kv) {
        const project::RunInput* in = r.input(kv.first);
        if (!in) return false;
        if (std::find(files.begin(), files.end(), kv.first) == files.end())
          return in->sha256.empty() && in->value == kv.second;
        return !in->sha256.empty() && in->sha256 == p_.hashOf(kv.second);
      });
      std::error_code ec;
      if (!same || !fs::exists(p_.outputFolder(r), ec)) continue;
      if (!mapId.empty()) {
        const auto v = versionMadeBy(r.id);
        if (!v || v->first != mapId) continue;
      }
      return &r;
    }
    return nullptr;
  }

  /// The map version (map id, version id) a run made.
  std::optional<std::pair<std::string, std::string>> versionMadeBy(const std::string& runId) const {
    if (runId.empty()) return std::nullopt;
    for (const project::MapRecord& m : p_.maps())
      for (const project::MapVersion& v : m.versions)
        if (v.run == runId) return std::make_pair(m.id, v.id);
    return std::nullopt;
  }

  /// What a step task's outcome names as its output: the map version it made, else its folder.
  std::string outputOf(const project::RunRecord& r) const {
    const auto v = versionMadeBy(r.id);
    return v ? v->first + "@" + v->second : r.output;
  }

  void runTask(const RecipeTask& t, TaskOutcome& out, core::Progress& progress) {
    switch (t.kind) {
      case RecipeTask::Kind::Step: return runStepTask(t, out, progress);
      case RecipeTask::Kind::Review: return runReviewTask(t, out, progress);
      case RecipeTask::Kind::Zones: return runZonesTask(t, out);
      case RecipeTask::Kind::Bundle: return runBundleTask(t, out);
    }
  }

  void runStepTask(const RecipeTask& t, TaskOutcome& out, core::Progress& progress) {
    const project::Step& step = project::stepNamed(t.step);
    auto params = step.makeParams();
    if (!t.params_file.empty()) params->loadYaml(core::readFile(t.params_file), t.params_file);
    if (!t.params_yaml.empty()) params->overlayYaml(t.params_yaml, recipe_.file);
    project::StepInputs inputs;
    for (const auto& [name, text] : t.inputs) inputs.set(name, resolveInput(t, *step.input(name), text));
    project::checkInputs(step, inputs);
    if (!forced(t)) {
      if (const project::RunRecord* same = sameRun(step, params->toYaml(), inputs, t.map_id)) {
        out.status = TaskStatus::Skipped, out.run = same->id;
        out.message = "unchanged: run " + same->id + " had these inputs (by content) and parameters";
        out.output = outputOf(*same);
        return;
      }
    }
    project::StepResult res;
    const project::RunRecord r = project::runStep(p_, step, *params, inputs, progress, t.map_id, &res);
    out.run = r.id;
    if (r.status == project::RunStatus::Cancelled) {
      out.status = TaskStatus::Cancelled, out.message = "cancelled";
    } else if (r.status != project::RunStatus::Succeeded) {
      out.status = TaskStatus::Failed, out.message = r.error;
    } else {
      out.status = TaskStatus::Ran, out.message = firstLine(r.summary);
      out.output = outputOf(r);
    }
  }

  void runReviewTask(const RecipeTask& t, TaskOutcome& out, core::Progress& progress) {
    const auto [mapId, version] = resolveMap(t, t.map);
    out.output = mapId + "@" + version;
    const bool had = p_.reviewOf(mapId, version) != nullptr;
    const bool refresh = forced(t) && had && !p_.reviewOf(mapId, version)->signoff;
    project::reviewVersion(p_, mapId, version, progress, refresh);
    review::Review& r = *p_.reviewOf(mapId, version);
    out.run = r.findings_run;
    const std::size_t open = r.openBlocking().size();
    if (r.signoff) {
      out.status = had ? TaskStatus::Skipped : TaskStatus::Ran;
      out.message = "signed by " + r.signoff->name + " (" + r.signoff->role + ") on " + r.signoff->time;
      return;
    }
    if (t.sign) {
      review::sign(r, {t.signoff.name, t.signoff.role, "", t.signoff.statement, ""},
                   p_.map(mapId)->version(version)->sha256);
      p_.save();
      out.status = TaskStatus::Ran;
      out.message = fmt::format("{} findings; signed by {} ({})", r.findings.size(), t.signoff.name, t.signoff.role);
      return;
    }
    out.status = had && !refresh ? TaskStatus::Skipped : TaskStatus::Ran;
    out.message = fmt::format("{} findings, {} blocking open; not signed", r.findings.size(), open);
  }

  void runZonesTask(const RecipeTask& t, TaskOutcome& out) {
    const bundle::ZoneSet z = bundle::readZoneSet(core::readFile(t.zones_file), t.zones_file);
    const project::ZoneSetRecord* before = p_.zoneSets(t.map);
    const std::string previous = before && !before->versions.empty() ? before->versions.back().id : "";
    const project::ZoneSetVersion& v = p_.addZoneSet(t.map, bundle::zoneSetJson(z));
    out.output = t.map + " zones " + v.id;
    if (v.id == previous) {
      out.status = TaskStatus::Skipped, out.message = "unchanged: zone set " + v.id + " is this file's";
      return;
    }
    p_.save();
    out.status = TaskStatus::Ran;
    out.message = fmt::format("zone set {}: {} zones, {} target poses", v.id, z.zones.size(), z.targets.size());
  }

  bundle::KeyPair signingKey(const RecipeTask& t) const {
    if (!t.demo_key) return bundle::loadKey(t.key);
    const std::string folder = p_.folder() + "/keys";
    std::error_code ec;
    if (!fs::exists(folder + "/" + t.key + ".key", ec)) return bundle::createKey(folder, t.key);
    return bundle::loadKey(folder + "/" + t.key + ".key");
  }

  void runBundleTask(const RecipeTask& t, TaskOutcome& out) {
    const auto [mapId, version] = resolveMap(t, t.map);
    const std::string file = p_.folder() + "/bundles/" + mapId + "-" + version + ".aditbundle";
    out.output = file;
    const bundle::KeyPair key = signingKey(t);
    if (!forced(t)) {
      for (const project::BundleRecord& b : p_.bundles()) {
        std::error_code ec;
        if (b.file == file && b.map_id == mapId && b.version == version && b.key_id == key.pub.id() &&
            fs::exists(file, ec) && p_.hashOf(file) == b.sha256) {
          // The layers may have changed since: then it is exported again.
          const project::ZoneSetRecord* z = p_.zoneSets(mapId);
          if (!z || z->versions.back().created <= b.created) {
            out.status = TaskStatus::Skipped, out.message = "unchanged: exported " + b.created;
            return;
          }
        }
      }
    }
    project::ExportOptions o;
    o.force = t.force, o.demo_key = t.demo_key, o.amcl_params = t.amcl_params;
    if (!t.cloud.empty()) {
      const auto [name, rest] = splitReference(t.cloud);
      o.cloud = name.empty() ? t.cloud
                             : resolveInput(t, project::StepInput("cloud", {ArtifactKind::Cloud}, true, ""), t.cloud);
    }
    core::createFolder(p_.folder() + "/bundles");
    const bundle::BundleSummary s = project::exportVersion(p_, mapId, version, key, file, o);
    out.status = TaskStatus::Ran;
    out.message = fmt::format("{} files, {:.1f} kB, signed with key {}{}", s.files.size(),
                              static_cast<double>(s.bytes) / 1e3, key.pub.id(), t.demo_key ? " (demo key)" : "");
  }

  void writeState() const {
    json j = core::reportHeader("adit-pipeline-state", 1);
    j["recipe"] = {{"file", recipe_.file}, {"name", recipe_.name}, {"description", recipe_.description}};
    j["started"] = result_.started, j["finished"] = result_.finished;
    json logs = json::array();
    for (const LogOutcome& l : result_.logs)
      logs.push_back(
          {{"name", l.name}, {"folder", l.folder}, {"bag", l.bag}, {"simulated", l.simulated}, {"seconds", l.seconds}});
    j["logs"] = logs;
    json tasks = json::array();
    for (const TaskOutcome& o : result_.tasks)
      tasks.push_back({{"id", o.id},
                       {"what", o.what},
                       {"status", toString(o.status)},
                       {"run", o.run},
                       {"output", o.output},
                       {"message", o.message},
                       {"seconds", o.seconds}});
    j["tasks"] = tasks;
    core::createFolder(fs::path(result_.state_file).parent_path().string());
    core::writeFileAtomic(result_.state_file, j.dump(2) + "\n");
  }

  project::Project& p_;
  const Recipe& recipe_;
  const PipelineOptions& options_;
  const PipelineObserver& observer_;
  PipelineResult result_;
};

}  // namespace

const char* toString(TaskStatus s) {
  switch (s) {
    case TaskStatus::Ran: return "ran";
    case TaskStatus::Skipped: return "skipped";
    case TaskStatus::Failed: return "failed";
    case TaskStatus::Cancelled: return "cancelled";
    case TaskStatus::NotReached: return "not reached";
  }
  return "?";
}

bool PipelineResult::ok() const {
  return std::all_of(tasks.begin(), tasks.end(), [](const TaskOutcome& t) {
    return t.status == TaskStatus::Ran || t.status == TaskStatus::Skipped;
  });
}

std::string pipelineStateFile(const project::Project& project, const std::string& recipeName) {
  return project.folder() + "/pipeline/" + recipeName + ".json";
}

PipelineResult runPipeline(project::Project& project, const Recipe& recipe, const PipelineOptions& options,
                           const PipelineObserver& observer) {
  return Runner(project, recipe, options, observer).run();
}

}  // namespace adit::pipeline
