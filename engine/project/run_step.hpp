#pragma once
// Running a step: executeStep runs it on the calling thread and turns its ending into a
// RunOutcome (core::Error -> failed with the engine's message, core::Cancelled ->
// cancelled, anything else -> failed as an internal error), removing a partial output
// folder. The GUI calls it on a worker thread between Project::beginRun and
// Project::finishRun on its own thread; runStep does all three in one call.

#include <string>
#include <vector>

#include "engine/core/progress.hpp"
#include "engine/project/project.hpp"
#include "engine/project/steps.hpp"

namespace adit::project {

/// Never throws.
RunOutcome executeStep(const Step& step, const StepParams& params, const std::vector<std::string>& inputs,
                       const std::string& outDir, core::Progress& progress) noexcept;

/// begin + execute + finish, saving the project before and after. Returns the finished record.
RunRecord runStep(Project& project, const Step& step, const StepParams& params, const std::vector<std::string>& inputs,
                  core::Progress& progress);

}  // namespace adit::project
