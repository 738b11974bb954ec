#include "engine/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/error.hpp"
#include "engine/core/progress.hpp"
#include "engine/sim/simulator.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit::sim;
namespace fs = std::filesystem;

namespace {

const std::string kLoop = R"(name: t
seed: 3
world:
  type: room_and_pillar
vehicle:
  type: lhd
  mission:
    start: [30, 5.5, 0]
    legs:
      - waypoints: [[45, 5.5]]
)";

std::string simulateError(const std::string& yaml) {
  adit::test::TempDir dir;
  try {
    const Scenario s = parseScenario(yaml, "s.yaml");
    adit::core::Progress p;
    simulate(s, dir.file("out"), p);
  } catch (const adit::core::Error& e) {
    EXPECT_FALSE(fs::exists(dir.file("out"))) << "output written for a bad scenario";
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(Scenario, EveryShippedScenarioParses) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(std::string(ADIT_SOURCE_DIR) + "/sample_logs")) {
    if (e.path().extension() != ".yaml") continue;
    const Scenario s = loadScenario(e.path().string());
    EXPECT_EQ(s.name, e.path().stem().string()) << "a scenario's name is its file name";
    ++n;
  }
  EXPECT_GE(n, 5u);
}

TEST(Scenario, DefaultsFollowTheVehicle) {
  const Scenario lhd = parseScenario(kLoop, "s.yaml");
  EXPECT_EQ(lhd.sensors.lidar.vfov_min_deg, -22.5);  // OS2-32 below horizon
  EXPECT_EQ(lhd.sensors.lidar.vfov_max_deg, 0.0);
  EXPECT_TRUE(lhd.sensors.lasers_2d);
  const Scenario drone = parseScenario("name: d\nworld:\n  type: coal_roadway\nvehicle:\n  type: drone\n", "d.yaml");
  EXPECT_FALSE(drone.sensors.lasers_2d);
  EXPECT_EQ(drone.sensors.lidar.vfov_max_deg, 22.5);
}

TEST(Scenario, UnknownKeyIsNamedWithItsLine) {
  std::string yaml = kLoop;
  yaml.replace(yaml.find("  mission:"), 0, "  wheels: 4\n");
  EXPECT_EQ(simulateError(yaml), "s.yaml: line 7: unknown key 'vehicle.wheels'");
}

TEST(Scenario, PillarLargerThanTheZoneIsNamedWithItsLineAndNothingIsWritten) {
  std::string yaml = kLoop;
  yaml.replace(yaml.find("vehicle:"), 0, "  room_and_pillar:\n    pillar_x: 150\n");
  const std::string e = simulateError(yaml);
  EXPECT_EQ(e.rfind("s.yaml: line 6: key 'world.room_and_pillar.pillar_x': a pillar of", 0), 0u) << e;
}

TEST(Scenario, BlastOnAnUnknownHeadingIsNamedWithItsLine) {
  std::string yaml = kLoop;
  yaml.replace(yaml.find("vehicle:"), 0, "  room_and_pillar:\n    blasts:\n      - heading: X7\n");
  const std::string e = simulateError(yaml);
  EXPECT_NE(e.find("s.yaml: line 7: key 'world.room_and_pillar.blasts[0].heading': unknown heading 'X7'"),
            std::string::npos)
      << e;
}

TEST(Scenario, RouteLeavingFreeSpaceIsNamedWithItsLine) {
  std::string yaml = kLoop;
  yaml.replace(yaml.find("[[45, 5.5]]"), 11, "[[45, 5.5], [45, 40]]");
  const std::string e = simulateError(yaml);
  EXPECT_NE(e.find("s.yaml: line 10: key 'vehicle.mission.legs[0]'"), std::string::npos) << e;
  EXPECT_NE(e.find("leaves free space"), std::string::npos) << e;
}

TEST(Scenario, ExistingOutputIsNeverOverwritten) {
  adit::test::TempDir dir;
  adit::test::writeText(dir.file("keep.txt"), "mine");
  const Scenario s = parseScenario(kLoop, "s.yaml");
  adit::core::Progress p;
  EXPECT_THROW(simulate(s, dir.path(), p), adit::core::Error);
  EXPECT_TRUE(fs::exists(dir.file("keep.txt")));
}
