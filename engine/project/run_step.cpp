#include "engine/project/run_step.hpp"

#include <chrono>
#include <filesystem>

#include "engine/core/error.hpp"
#include "engine/project/step_registry.hpp"

namespace adit::project {
namespace fs = std::filesystem;

StepResult executeStep(const Step& step, const StepParams& params, const StepInputs& inputs, const std::string& outDir,
                       OutputMode mode, core::Progress& progress) noexcept {
  StepResult r;
  std::error_code ec;
  const bool existed = fs::exists(outDir, ec);
  const auto t0 = std::chrono::steady_clock::now();
  r.outcome = core::runCatching([&] {
    try {
      checkInputs(step, inputs);
      r.report = step.run(StepContext{params, inputs, outDir, progress, mode});
      progress.finish();
    } catch (const core::Refused&) {
      r.refused = true;
      throw;
    }
  });
  r.duration_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!r.outcome.ok() && !r.refused && !existed) fs::remove_all(outDir, ec);  // a partial result of this run only
  return r;
}

RunOutcome runOutcomeOf(const StepResult& r) {
  RunOutcome o;
  switch (r.outcome.kind) {
    case core::OutcomeKind::Succeeded: o.status = RunStatus::Succeeded; break;
    case core::OutcomeKind::Cancelled: o.status = RunStatus::Cancelled; break;
    case core::OutcomeKind::Failed:
    case core::OutcomeKind::InternalError: o.status = RunStatus::Failed; break;
  }
  o.error = r.outcome.message;
  o.summary = r.report.summary;
  o.duration_s = r.duration_s;
  o.map_details = r.report.map_details_json;
  return o;
}

std::vector<std::pair<std::string, std::string>> recordedInputs(const Step& step, const StepInputs& inputs,
                                                                std::vector<std::string>* fileInputs) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const StepInput& in : step.inputs) {
    if (!inputs.has(in.name)) continue;
    out.emplace_back(in.name, inputs.get(in.name));
    std::error_code ec;
    if (in.isFile() && fileInputs && fs::exists(inputs.get(in.name), ec)) fileInputs->push_back(in.name);
  }
  return out;
}

StepInputs withParentMap(const Project& project, const Step& step, StepInputs inputs, const std::string& mapId) {
  if (mapId.empty()) return inputs;
  for (const StepOutput& out : step.outputs)
    if (!out.parent_input.empty() && !inputs.has(out.parent_input))
      if (const MapRecord* m = project.map(mapId))
        inputs.set(out.parent_input, project.absolutePath(m->current().path));
  return inputs;
}

RunRecord runStep(Project& project, const Step& step, const StepParams& params, const StepInputs& given,
                  core::Progress& progress, const std::string& mapId, StepResult* result) {
  const StepInputs inputs = withParentMap(project, step, given, mapId);
  checkInputs(step, inputs);  // before a run is recorded: a typo is not a failed run
  std::vector<std::string> files;
  const RunRecord r = project.beginRun(step.name, params.toYaml(), recordedInputs(step, inputs, &files), files);
  project.save();
  const StepResult res = executeStep(step, params, inputs, project.outputFolder(r), OutputMode::ProjectRun, progress);
  project.finishRun(r.id, runOutcomeOf(res), mapId);
  project.save();
  if (result) *result = res;
  return *project.run(r.id);
}

}  // namespace adit::project
