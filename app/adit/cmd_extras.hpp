#pragma once
// The extras of the step commands that have some (internal to app/adit).

#include "app/adit/step_command.hpp"

namespace adit::cli {

/// simulate --cache DIR: reuse or fill a cache folder, print the run folder.
StepCommandExtras simulateExtras();
/// merge --list | --restore VERSION | --remap MAP.yaml: the version history of the
/// output folder (or, with --project, of the project's map --map-id).
StepCommandExtras mergeExtras();

}  // namespace adit::cli
