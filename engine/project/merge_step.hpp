#pragma once
// The "merge" step: merge::MergeParams as parameters, merge::MapMerger of an update map
// into a base map and its writers; in plain mode the output folder keeps the version
// history (engine/merge/merge_history.hpp), in a project the project does (internal to engine/project;
// step_registry.cpp registers it).

#include "engine/project/step.hpp"

namespace adit::project {

Step makeMergeStep();

}  // namespace adit::project
