#pragma once
// The "correct" step: correct::CorrectParams as parameters, correct::runCorrection of a log
// against a global point-cloud map, the start found by search (internal to engine/project;
// steps.cpp registers it).

#include "engine/project/steps.hpp"

namespace adit::project {

Step makeCorrectStep();

}  // namespace adit::project
