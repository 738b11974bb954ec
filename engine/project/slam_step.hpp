#pragma once
// The "slam" step: lio::SlamParams as parameters, lio::runSlam on one log (internal to
// engine/project; steps.cpp registers it).

#include "engine/project/steps.hpp"

namespace adit::project {

Step makeSlamStep();

}  // namespace adit::project
