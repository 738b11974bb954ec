// Project: the runs of engine steps (begin, finish with output hashes and map versions).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"
#include "engine/core/report_header.hpp"
#include "engine/core/utc_time.hpp"
#include "engine/project/project.hpp"
#include "engine/project/step_registry.hpp"

namespace adit::project {
namespace fs = std::filesystem;

const RunInput* RunRecord::input(const std::string& name) const {
  for (const RunInput& in : inputs)
    if (in.name == name) return &in;
  return nullptr;
}

const RunRecord* Project::run(const std::string& id) const {
  const auto it = std::find_if(runs_.begin(), runs_.end(), [&](const RunRecord& r) { return r.id == id; });
  return it == runs_.end() ? nullptr : &*it;
}

RunRecord Project::beginRun(const std::string& step, const std::string& paramsYaml,
                            const std::vector<std::pair<std::string, std::string>>& inputs,
                            const std::vector<std::string>& fileInputs) {
  int next = 1;
  for (const RunRecord& r : runs_) next = std::max(next, std::atoi(r.id.c_str()) + 1);
  RunRecord r;
  r.id = std::to_string(next);
  r.id.insert(0, r.id.size() < 4 ? 4 - r.id.size() : 0, '0');
  r.step = step;
  r.params = paramsYaml;
  for (const auto& [name, value] : inputs) {
    RunInput in{name, value, ""};
    if (std::find(fileInputs.begin(), fileInputs.end(), name) != fileInputs.end()) {
      in.value = storedPath(value);
      in.sha256 = hashOf(value);
      // A log a run reads is a log of the project (referenced, not copied).
      if (artifactKindOf(value) == ArtifactKind::Log) addLog(value);
    }
    r.inputs.push_back(std::move(in));
  }
  r.output = "runs/" + r.id + "-" + step;
  // Never reuse a folder that something else left behind.
  for (int k = 2; fs::exists(absolutePath(r.output)); ++k)
    r.output = "runs/" + r.id + "-" + step + "-" + std::to_string(k);
  r.tool = core::toolVersion();
  r.started = core::utcNow();
  r.status = RunStatus::Running;
  runs_.push_back(r);
  modified_ = true;
  return r;
}

void Project::finishRun(const std::string& id, const RunOutcome& outcome, const std::string& mapId) {
  const auto it = std::find_if(runs_.begin(), runs_.end(), [&](const RunRecord& r) { return r.id == id; });
  if (it == runs_.end()) throw core::Error(file(), "run " + id, "no such run");
  if (it->status != RunStatus::Running) throw core::Error(file(), "run " + id, "has finished already");
  if (outcome.status == RunStatus::Running) throw core::Error(file(), "run " + id, "a run cannot finish as running");
  it->status = outcome.status;
  it->error = outcome.error;
  it->summary = outcome.summary;
  it->finished = core::utcNow();
  it->duration_s = outcome.duration_s;
  modified_ = true;
  if (outcome.status != RunStatus::Succeeded) return;
  const std::string runId = it->id;
  for (const Artifact& a : listArtifacts(outputFolder(*it)))
    it->outputs.push_back({storedPath(a.path), a.kind, hashOf(a.path)});
  const RunRecord rec = *it;  // addLog and the map versions may grow runs_' neighbours
  for (const RunOutput& o : rec.outputs)
    if (o.kind == ArtifactKind::Log) addLog(absolutePath(o.path));

  // The step's map outputs become map versions.
  const Step* step = findStep(rec.step);
  if (!step) return;
  for (const StepOutput& out : step->outputs) {
    if (out.map_operation.empty()) continue;
    const std::string path = outputFolder(rec) + "/" + out.file;
    std::error_code ec;
    if (!fs::exists(path, ec)) continue;
    std::string mid = mapId;
    std::string parent;
    if (const RunInput* in = out.parent_input.empty() ? nullptr : rec.input(out.parent_input)) {
      const std::string parentPath = absolutePath(in->value);
      auto known = mapVersionOf(parentPath);
      if (!known) {
        // A base made outside the project comes in first, as its map's first version.
        importMap(mid.empty() ? rec.step + "-" + runId + "-base" : mid, parentPath);
        known = mapVersionOf(parentPath);
      }
      if (mid.empty()) mid = known->first->id;
      if (mid == known->first->id) parent = known->second->id;
    }
    if (mid.empty()) mid = rec.step + "-" + runId;
    MapVersion v;
    v.operation = out.map_operation;
    v.parent = parent;
    const MapRecord* existing = map(mid);
    if (v.operation == "mapping" && existing) {
      v.operation = "remap";  // a fresh full map under an id that has versions: a new chain
      v.details = nlohmann::json{{"replaces", existing->current().id}}.dump();
    }
    if (v.operation == "merge" || v.operation == "edit") {
      if (v.parent.empty() && existing) v.parent = existing->current().id;
      v.details = outcome.map_details.empty() ? "{}" : outcome.map_details;
    }
    v.path = storedPath(path);
    v.sha256 = hashOf(path);
    v.run = runId;
    addMapVersion(mid, out.kind, std::move(v));
  }
}

std::vector<Artifact> Project::outputs(const RunRecord& run) const {
  if (run.status != RunStatus::Succeeded) return {};
  return listArtifacts(outputFolder(run));
}

const RunRecord* Project::producerOf(const std::string& path, const std::string& sha256) const {
  const std::string stored = storedPath(path);
  for (const RunRecord& r : runs_)
    for (const RunOutput& o : r.outputs)
      if (o.path == stored) return &r;
  if (sha256.empty()) return nullptr;
  for (const RunRecord& r : runs_)
    for (const RunOutput& o : r.outputs)
      if (o.sha256 == sha256) return &r;
  return nullptr;
}

}  // namespace adit::project
