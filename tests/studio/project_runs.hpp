#pragma once
// Runs for the studio's page tests: a registered step run into a project (as the Run menu
// does), and the kidnapped localization (rp_kidnap on its true map: one delocalization).

#include <string>

#include "engine/project/project.hpp"
#include "engine/project/step.hpp"

namespace adit::test {

/// `paramsYaml` changes the step's defaults ("" for none).
project::RunRecord runInProject(project::Project& p, const std::string& step, const project::StepInputs& inputs,
                                const std::string& paramsYaml = "");

/// localize on the rp_kidnap sample log with its true map, start pose and truth.
project::RunRecord runKidnappedLocalization(project::Project& p);

}  // namespace adit::test
