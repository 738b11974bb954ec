#pragma once
// The "mapcheck" step: grid::MetricsParams as parameters, grid::compareMaps of a map
// against a truth map and its writer (internal to engine/project; step_registry.cpp registers it).

#include "engine/project/step.hpp"

namespace adit::project {

Step makeMapcheckStep();

}  // namespace adit::project
