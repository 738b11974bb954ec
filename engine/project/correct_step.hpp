#pragma once
// The "correct" step: correct::CorrectParams as parameters, correct::runCorrection of a log
// against a global point-cloud map (the start from a pose, a marker or a search) and its
// writers, with the marker tables when the truth is given (internal to engine/project; step_registry.cpp registers it).

#include "engine/project/step.hpp"

namespace adit::project {

Step makeCorrectStep();

}  // namespace adit::project
