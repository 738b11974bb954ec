#include "engine/project/run_step.hpp"

#include <filesystem>

#include "engine/core/error.hpp"

namespace adit::project {
namespace fs = std::filesystem;

RunOutcome executeStep(const Step& step, const StepParams& params, const std::vector<std::string>& inputs,
                       const std::string& outDir, core::Progress& progress) noexcept {
  RunOutcome outcome;
  std::error_code ec;
  const bool existed = fs::exists(outDir, ec);
  try {
    if (inputs.size() != step.inputs.size())
      throw core::Error(
          "", "step '" + step.name + "'",
          "needs " + std::to_string(step.inputs.size()) + " input(s), got " + std::to_string(inputs.size()));
    step.run(params, inputs, outDir, progress);
    progress.finish();
    return outcome;
  } catch (const core::Cancelled&) {
    outcome = {RunStatus::Cancelled, "cancelled"};
  } catch (const core::Error& e) {
    outcome = {RunStatus::Failed, e.what()};
  } catch (const std::exception& e) {
    outcome = {RunStatus::Failed, std::string("internal error in step '") + step.name + "': " + e.what()};
  } catch (...) {
    outcome = {RunStatus::Failed, "internal error in step '" + step.name + "'"};
  }
  if (!existed) fs::remove_all(outDir, ec);  // a partial result of this run only
  return outcome;
}

RunRecord runStep(Project& project, const Step& step, const StepParams& params, const std::vector<std::string>& inputs,
                  core::Progress& progress) {
  const RunRecord r = project.beginRun(step.name, params.toYaml(), inputs);
  project.save();
  const RunOutcome outcome = executeStep(step, params, inputs, project.outputFolder(r), progress);
  project.finishRun(r.id, outcome);
  project.save();
  return *project.run(r.id);
}

}  // namespace adit::project
