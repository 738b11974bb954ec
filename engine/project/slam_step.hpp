#pragma once
// The "slam" step: lio::SlamParams as parameters, lio::runSlam on one log and its writer
// (internal to engine/project; step_registry.cpp registers it).

#include "engine/project/step.hpp"

namespace adit::project {

Step makeSlamStep();

}  // namespace adit::project
