#pragma once
// The "eval" step: eval::EvalRunParams as parameters, eval::runEval of an estimate against
// a reference and its writer (internal to engine/project; step_registry.cpp registers it).

#include "engine/project/step.hpp"

namespace adit::project {

Step makeEvalStep();

}  // namespace adit::project
