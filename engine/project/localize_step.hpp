#pragma once
// The "localize" step: amcl::AmclParams as parameters, amcl::runLocalize of a log on a grid
// map and its writer (internal to engine/project; step_registry.cpp registers it).

#include "engine/project/step.hpp"

namespace adit::project {

Step makeLocalizeStep();

}  // namespace adit::project
