#pragma once
// The "edit" step: the edits of an EDITS.json applied to a map (review::applyEdits); its
// map.yaml is the map's next version (operation "edit", parent: the edited version). Internal
// to engine/project; step_registry.cpp registers it.

#include "engine/project/step.hpp"

namespace adit::project {

Step makeEditStep();

}  // namespace adit::project
