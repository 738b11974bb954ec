// Zones read from their JSON with clear messages, and rasterised into the masks a nav2
// vehicle reads: the keepout mask 100 inside keepout zones, the speed mask giving back each
// zone's limit through the filter-info base and multiplier.
#include <gtest/gtest.h>

#include "engine/bundle/masks.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/io/grid_map_file.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;

namespace {

core::GridMap geometry() { return core::GridMap(100, 80, 0.1, core::Pose2(-2, -1, 0), 0); }

int cellAt(const core::GridMap& m, double x, double y) {
  return m.at(static_cast<int>((x - m.origin.x) / m.resolution), static_cast<int>((y - m.origin.y) / m.resolution));
}

}  // namespace

TEST(Zones, BadZonesAreNamedWithTheEntryAndTheProblem) {
  const auto err = [](const std::string& json) { return test::errorOf([&] { bundle::readZoneSet(json, "z.json"); }); };
  EXPECT_EQ(err(R"({"zones": [{"type": "fence", "polygon": [[0,0],[1,0],[1,1]]}]})"),
            "z.json: zones[0].type: 'fence' is not a zone type (keepout or speed)");
  EXPECT_EQ(err(R"({"zones": [{"type": "keepout", "polygon": [[0,0],[1,0]]}]})"),
            "z.json: zones[0].polygon: a zone needs at least 3 points");
  EXPECT_EQ(err(R"({"zones": [{"type": "speed", "polygon": [[0,0],[1,0],[1,1]]}]})"),
            "z.json: zones[0]: a speed zone needs either 'percent' or 'speed_mps'");
  EXPECT_EQ(err(R"({"zones": [{"type": "speed", "percent": 140, "polygon": [[0,0],[1,0],[1,1]]}]})"),
            "z.json: zones[0].percent: expected 1 to 100");
  EXPECT_EQ(err(R"({"zones": [{"id": "A", "type": "keepout", "polygon": [[0,0],[1,0],[1,1]]},
                               {"id": "A", "type": "keepout", "polygon": [[0,0],[1,0],[1,1]]}]})"),
            "z.json: zones[1].id: 'A' is used twice");
  EXPECT_EQ(err(R"({"targets": [{"kind": "dump", "x": 1, "y": 2}]})"),
            "z.json: targets[0].name: a target pose needs a name");
  const bundle::ZoneSet z = bundle::readZoneSet(
      R"({"zones": [{"id": "S", "type": "speed", "speed_mps": 1.5, "polygon": [[0,0],[1,0],[1,1]]}],
          "targets": [{"name": "park", "kind": "parking", "x": 1, "y": 2, "yaw_deg": 45}]})",
      "z.json");
  EXPECT_EQ(bundle::readZoneSet(bundle::zoneSetJson(z), "again").targets.at(0).name, "park");
  EXPECT_NE(bundle::targetsYaml(z).find("{name: \"park\", kind: \"parking\", x: 1, y: 2, yaw_deg: 45}"),
            std::string::npos)
      << bundle::targetsYaml(z);
}

TEST(Masks, PercentZonesReadBackAsTheirLimitThroughNav2sConversion) {
  const bundle::ZoneSet z = bundle::readZoneSet(R"({"zones": [
      {"type": "keepout", "polygon": [[0, 0], [1, 0], [1, 1], [0, 1]]},
      {"type": "speed", "percent": 40, "polygon": [[3, 0], [5, 0], [5, 2], [3, 2]]},
      {"type": "speed", "percent": 25, "polygon": [[4, 1], [6, 1], [6, 3], [4, 3]]}]})",
                                                "z.json");
  const bundle::Masks m = bundle::rasterise(z, geometry());
  test::TempDir dir;
  const auto files = bundle::writeMasks(dir.path(), m);
  EXPECT_EQ(files, (std::vector<std::string>{"keepout_mask.yaml", "keepout_mask.pgm", "speed_mask.yaml",
                                             "speed_mask.png", "filter_info.yaml"}));
  // As map_server loads them.
  const core::GridMap keepout = io::readGridMap(dir.file("keepout_mask.yaml")).map;
  const core::GridMap speed = io::readGridMap(dir.file("speed_mask.yaml")).map;
  EXPECT_EQ(cellAt(keepout, 0.5, 0.5), 100);
  EXPECT_EQ(cellAt(keepout, 2.5, 0.5), 0);
  EXPECT_DOUBLE_EQ(bundle::speedLimitOf(cellAt(speed, 3.5, 0.5), m.speed_info), 40);
  EXPECT_DOUBLE_EQ(bundle::speedLimitOf(cellAt(speed, 4.5, 1.5), m.speed_info),
                   25);               // the lower limit where they overlap
  EXPECT_EQ(cellAt(speed, 8, 5), 0);  // no limit
  EXPECT_EQ(speed.width, 100);
  EXPECT_DOUBLE_EQ(speed.origin.x, -2);
  const std::string info = core::readFile(dir.file("filter_info.yaml"));
  EXPECT_NE(info.find("type: 1\n"), std::string::npos) << info;
  EXPECT_NE(info.find("base: 100.0\n    multiplier: -1.0"), std::string::npos) << info;
}

TEST(Masks, AbsoluteLimitsUseType2AndMixingKindsIsRefused) {
  bundle::ZoneSet z = bundle::readZoneSet(
      R"({"zones": [{"type": "speed", "speed_mps": 1.5, "polygon": [[0, 0], [1, 0], [1, 1], [0, 1]]}]})", "z.json");
  const bundle::Masks m = bundle::rasterise(z, geometry());
  EXPECT_EQ(m.speed_info.type, 2);
  EXPECT_NEAR(bundle::speedLimitOf(cellAt(m.speed, 0.5, 0.5), m.speed_info), 1.5, 1e-9);
  EXPECT_FALSE(m.has_keepout);
  z.zones.push_back(z.zones[0]);
  z.zones.back().speed_mps = 0, z.zones.back().percent = 50;
  EXPECT_NE(test::errorOf([&] { bundle::rasterise(z, geometry()); }).find("mix percent and absolute"),
            std::string::npos);
}
