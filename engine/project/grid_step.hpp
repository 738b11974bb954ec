#pragma once
// The "grid" step: grid::GridParams as parameters, grid::runGrid on a log and a trajectory
// and its writer (internal to engine/project; step_registry.cpp registers it).

#include "engine/project/step.hpp"

namespace adit::project {

Step makeGridStep();

}  // namespace adit::project
