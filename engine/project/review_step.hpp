#pragma once
// The "review" step: review::ReviewParams as parameters, review::findFindings on a map version
// (with its previous version and the update's changed regions, and the 3D map's wall band when
// there is one); writes findings.json and review.md (internal to engine/project;
// step_registry.cpp registers it). `adit review` keeps the review itself in the project.

#include "engine/project/step.hpp"

namespace adit::project {

Step makeReviewStep();

}  // namespace adit::project
