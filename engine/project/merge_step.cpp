#include "engine/project/merge_step.hpp"

#include "engine/core/error.hpp"
#include "engine/io/text_lines.hpp"
#include "engine/merge/merge_run.hpp"

namespace adit::project {

Step makeMergeStep() {
  Step s;
  s.name = "merge";
  s.title = "Map update (merge)";
  s.description = "Map update after blasting: align, clean and merge an update map B into the current map A";
  s.inputs = {{"base",
               {ArtifactKind::GridMap},
               false,
               "Current map A (map_server YAML); default: the output folder's (or the project map's) current version",
               "",
               ""},
              {"update", {ArtifactKind::GridMap}, true, "Update map B of the changed area (map_server YAML)", "", ""},
              {"initial",
               {},
               false,
               "Initial guess of B in A's frame (the localization at the start of the update drive; default 0,0,0)",
               "",
               "x,y,yaw_deg"},
              {"truth",
               {ArtifactKind::GridMap},
               false,
               "Truth map (map_server YAML): report the merged map's quality against it",
               "",
               ""},
              {"accept",
               {},
               false,
               "Merge even if the alignment is refused, after looking at it: why (recorded in the version with the "
               "refusal and its numbers)",
               "",
               "reason"}};
  s.outputs = {{"map.yaml", ArtifactKind::GridMap, "the merged map C", "merge", "base"},
               {"update.yaml", ArtifactKind::GridMap, "the update map B as it was merged", "", ""},
               {"diff.json", ArtifactKind::Other, "alignment, overlap, changed regions, metrics", "", ""},
               {"changes.png", ArtifactKind::Other, "the changed regions outlined", "", ""}};
  s.input("initial")->check = [](const std::string& v) { io::text::parsePose2Deg(v, "initial"); };
  s.makeParams = [] { return std::make_unique<ParamsOf<merge::MergeParams>>(); };
  s.run = [](const StepContext& c) {
    merge::MergeInput input;
    input.base = c.inputs.get("base");
    input.update = c.inputs.get("update");
    input.truth = c.inputs.get("truth");
    input.params = paramsAs<merge::MergeParams>(c.params);
    if (c.inputs.has("initial")) input.initial = io::text::parsePose2Deg(c.inputs.get("initial"), "initial");
    input.accept = c.inputs.get("accept");
    // A plain folder keeps its own version history; in a project the project keeps it.
    const merge::MergeOutcome o = c.mode == OutputMode::Plain ? merge::mergeIntoHistory(input, c.out_dir, c.progress)
                                                              : merge::mergeIntoFolder(input, c.out_dir, c.progress);
    return StepReport{o.summary, {}, o.version_details_json};
  };
  return s;
}

}  // namespace adit::project
