#include "engine/project/edit_step.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/core/report_header.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/review/edits.hpp"

namespace adit::project {

Step makeEditStep() {
  Step s;
  s.name = "edit";
  s.title = "Edit a map";
  s.description = "Apply edits (erase, draw a wall, fill unknown) to a map: the result is the map's next version";
  s.inputs = {{"map", {ArtifactKind::GridMap}, true, "The map version to edit (map_server YAML)", "MAP"},
              {"edits", {ArtifactKind::Other}, true, "EDITS.json: erase / wall / fill_unknown operations"}};
  s.outputs = {{"map.yaml", ArtifactKind::GridMap, "the edited map", "edit", "map"},
               {"edits.json", ArtifactKind::Other, "the edits applied, with the cells each changed", "", ""}};
  s.makeParams = [] { return std::make_unique<ParamsOf<core::NoParams>>(); };
  s.run = [](const StepContext& c) {
    const std::vector<review::MapEdit> edits =
        review::readEdits(core::readFile(c.inputs.get("edits")), c.inputs.get("edits"));
    const io::LoadedMap map = io::readGridMap(c.inputs.get("map"));
    std::vector<std::size_t> changed;
    const core::GridMap edited = review::applyEdits(map.map, edits, &changed);
    core::createFolder(c.out_dir);
    io::writeGridMap(c.out_dir + "/map.yaml", edited);
    nlohmann::json j = core::reportHeader("adit-map-edits", 1);
    j["map"] = c.inputs.get("map");
    j["edits"] = nlohmann::json::parse(review::editsJson(edits))["edits"];
    for (std::size_t i = 0; i < changed.size(); ++i) j["edits"][i]["cells_changed"] = changed[i];
    core::writeFileAtomic(c.out_dir + "/edits.json", j.dump(2) + "\n");
    std::size_t total = 0;
    for (std::size_t n : changed) total += n;
    StepReport r{fmt::format("edit: {} edit(s), {} cell(s) changed\n", edits.size(), total), {}, j.dump()};
    return r;
  };
  return s;
}

}  // namespace adit::project
