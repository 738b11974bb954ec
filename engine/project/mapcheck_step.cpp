#include "engine/project/mapcheck_step.hpp"

#include "engine/grid/map_report.hpp"
#include "engine/io/grid_map_file.hpp"

namespace adit::project {

Step makeMapcheckStep() {
  Step s;
  s.name = "mapcheck";
  s.title = "Map check";
  s.description = "Check a grid map against a truth map: wall precision and recall, wall distance, double walls, omega";
  s.inputs = {{"map", {ArtifactKind::GridMap}, true, "Grid map (map_server YAML)", "MAP", ""},
              {"truth", {ArtifactKind::GridMap}, true, "Truth (or reference) map (map_server YAML)", "", ""}};
  s.input("truth")->prefer = {"truth_map.yaml"};
  s.outputs = {{"mapcheck.json", ArtifactKind::Other, "every metric", "", ""},
               {"mapcheck.md", ArtifactKind::Other, "the metrics for people", "", ""},
               {"comparison.png", ArtifactKind::Other, "the map over the truth", "", ""}};
  s.options = {{"--region",
                "region",
                "",
                "observed: truth walls next to cells the map knows; all: every truth wall",
                {"observed", "all"},
                {}}};
  s.makeParams = [] { return std::make_unique<ParamsOf<grid::MetricsParams>>(); };
  s.run = [](const StepContext& c) {
    grid::MapCheckReport r;
    r.params = paramsAs<grid::MetricsParams>(c.params);
    r.map_name = c.inputs.get("map");
    r.truth_name = c.inputs.get("truth");
    const io::LoadedMap m = io::readGridMap(r.map_name), t = io::readGridMap(r.truth_name);
    r.metrics = grid::compareMaps(m.map, t.map, r.params, r.map_name);
    grid::writeMapCheck(c.out_dir, r, m.map, t.map);
    return StepReport{grid::mapCheckSummary(r), {}, ""};
  };
  return s;
}

}  // namespace adit::project
