#pragma once
// The "grid" step: grid::GridParams as parameters, grid::runGrid on a log and a
// trajectory (internal to engine/project; steps.cpp registers it).

#include "engine/project/steps.hpp"

namespace adit::project {

Step makeGridStep();

}  // namespace adit::project
