#include "tests/engine/pipeline/room_recipe.hpp"

#include "engine/core/grid_map.hpp"
#include "engine/io/grid_map_file.hpp"

namespace adit::test {

void writeRoomMap(const std::string& yamlPath, int shift) {
  // 10 m x 8 m of free space inside one-cell walls, unknown outside.
  core::GridMap m(260, 220, 0.05, core::Pose2(-1.0, -1.0, 0.0), core::GridMap::kUnknown);
  for (int y = 20; y <= 180; ++y)
    for (int x = 20 + shift; x <= 220 + shift; ++x)
      m.at(x, y) = (y == 20 || y == 180 || x == 20 + shift || x == 220 + shift) ? 100 : 0;
  io::writeGridMap(yamlPath, m);
}

std::string writeRoomRecipe(const TempDir& dir) {
  writeRoomMap(dir.file("room.yaml"));
  writeRoomMap(dir.file("truth.yaml"));
  writeRoomMap(dir.file("truth2.yaml"));
  // Erase a 20 cm square in the middle of the free space: changes nothing a review objects to.
  writeText(dir.file("edits.json"),
            R"({"edits": [{"op": "erase", "polygon": [[4.0, 3.0], [4.2, 3.0], [4.2, 3.2], [4.0, 3.2]]}]})");
  writeText(dir.file("zones.json"), R"({"zones": [{"id": "K1", "type": "keepout", "name": "pillar",
      "polygon": [[1, 1], [2, 1], [2, 2], [1, 2]]}], "targets": [{"name": "dump", "kind": "dump", "x": 5, "y": 4, "yaw_deg": 90}]})");
  writeText(dir.file("recipe.yaml"), R"(name: room
description: a synthetic room, edited, checked, reviewed and bundled
tasks:
  - id: check
    step: mapcheck
    inputs: {map: room.yaml, truth: truth.yaml}
  - id: edited
    step: edit
    map_id: room
    inputs: {map: room.yaml, edits: edits.json}
  - id: check-edited
    step: mapcheck
    inputs: {map: $edited/map.yaml, truth: truth2.yaml}
    params: {tolerance: 2}
  - id: review
    review: {map: $edited, sign: {name: A. Tester, role: test, statement: checked by a test}}
  - id: layers
    zones: {map: room, file: zones.json}
  - id: bundle
    bundle: {map: $edited, key: demo, demo_key: true}
)");
  return dir.file("recipe.yaml");
}

}  // namespace adit::test
