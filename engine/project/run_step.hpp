#pragma once
// Running a step: executeStep runs it on the calling thread and says how it ended (the
// error-to-status mapping is core::outcomeOf's), removing a partial output folder (a
// refused step keeps the files that say why). The CLI calls it for a plain output folder;
// runStep does a project's whole run (begin, execute, finish, saving before and after);
// the studio calls executeStep on a worker thread between Project::beginRun and
// Project::finishRun on its own thread.

#include <string>

#include "engine/core/outcome.hpp"
#include "engine/core/progress.hpp"
#include "engine/project/project.hpp"
#include "engine/project/step.hpp"

namespace adit::project {

struct StepResult {
  core::Outcome outcome;
  bool refused = false;  ///< failed, and its output folder kept
  StepReport report;
  double duration_s = 0;
};

/// Never throws.
StepResult executeStep(const Step& step, const StepParams& params, const StepInputs& inputs, const std::string& outDir,
                       OutputMode mode, core::Progress& progress) noexcept;

/// How a project records a step's ending.
RunOutcome runOutcomeOf(const StepResult& r);

/// Project::beginRun's view of a run's inputs: (name, value) pairs and which are files.
std::vector<std::pair<std::string, std::string>> recordedInputs(const Step& step, const StepInputs& inputs,
                                                                std::vector<std::string>* fileInputs);

/// A merge-like step run in a project without its parent map given takes map `mapId`'s
/// current version (returns the inputs unchanged otherwise).
StepInputs withParentMap(const Project& project, const Step& step, StepInputs inputs, const std::string& mapId);

/// begin + execute + finish, saving the project before and after. Returns the finished
/// record; *result (when given) gets the step's own report.
RunRecord runStep(Project& project, const Step& step, const StepParams& params, const StepInputs& inputs,
                  core::Progress& progress, const std::string& mapId = "", StepResult* result = nullptr);

}  // namespace adit::project
