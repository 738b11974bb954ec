#pragma once
// The "localize" step: amcl::AmclParams as parameters, amcl::runLocalize of a log on a grid
// map (internal to engine/project; steps.cpp registers it).

#include "engine/project/steps.hpp"

namespace adit::project {

Step makeLocalizeStep();

}  // namespace adit::project
