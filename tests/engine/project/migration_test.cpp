// A project written by format 1 (Adit before map versions and hashes) opens: read-only as it
// is, for writing migrated to the current format with the old file kept beside it.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/project/project.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using project::Project;
namespace fs = std::filesystem;

namespace {

// What the format 1 writer wrote for a project with a simulated log, a grid run and a
// failed run (inputs as bare paths, no hashes, no maps).
const char* kFormat1 = R"({
  "created": "2026-11-02T08:00:00Z",
  "format": "adit-project",
  "format_version": 1,
  "logs": [ { "added": "2026-11-02T08:01:00Z", "path": "runs/0001-simulate/log.bag" } ],
  "name": "level 3",
  "runs": [
    { "error": "", "finished": "2026-11-02T08:01:00Z", "id": "0001", "inputs": [], "output": "runs/0001-simulate",
      "params": "name: tiny\n", "started": "2026-11-02T08:00:10Z", "status": "succeeded", "step": "simulate" },
    { "error": "", "finished": "2026-11-02T08:03:00Z", "id": "0002",
      "inputs": [ "runs/0001-simulate/log.bag", "runs/0001-simulate/truth_front_body.tum" ],
      "output": "runs/0002-grid", "params": "method: flattened\n", "started": "2026-11-02T08:02:00Z",
      "status": "succeeded", "step": "grid" },
    { "error": "no LaserScan topic", "finished": "2026-11-02T08:04:00Z", "id": "0003", "inputs": [ "x.bag" ],
      "output": "runs/0003-slam", "params": "", "started": "2026-11-02T08:03:30Z", "status": "failed",
      "step": "slam" }
  ]
}
)";

void makeFormat1Project(const std::string& dir) {
  fs::create_directories(dir + "/runs/0001-simulate");
  fs::create_directories(dir + "/runs/0002-grid");
  test::writeText(dir + "/runs/0001-simulate/log.bag", "x");
  test::writeText(dir + "/runs/0001-simulate/truth_front_body.tum", "0 0 0 0 0 0 0 1\n");
  test::writeText(dir + "/runs/0002-grid/map.pgm", "P5\n1 1\n255\n\xfe");
  test::writeText(dir + "/runs/0002-grid/map.yaml", "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  test::writeText(dir + "/project.json", kFormat1);
}

}  // namespace

TEST(Migration, AFormatOneProjectOpensReadOnlyAsItIs) {
  test::TempDir dir;
  makeFormat1Project(dir.file("old"));
  const Project p = Project::open(dir.file("old"), Project::Access::ReadOnly);
  EXPECT_EQ(p.openedFormatVersion(), 1);
  EXPECT_EQ(p.name(), "level 3");
  EXPECT_EQ(core::readFile(dir.file("old/project.json")), kFormat1);  // not rewritten
}

TEST(Migration, OpeningAFormatOneProjectForWritingMigratesItAndKeepsTheOldFile) {
  test::TempDir dir;
  makeFormat1Project(dir.file("old"));
  {
    const Project p = Project::open(dir.file("old"));
    EXPECT_EQ(p.openedFormatVersion(), 1);
    // Inputs get their names from the step, files their hashes.
    const auto* grid = p.run("0002");
    ASSERT_EQ(grid->inputs.size(), 2u);
    EXPECT_EQ(grid->inputs[0].name, "log");
    EXPECT_EQ(grid->inputs[1].name, "trajectory");
    EXPECT_EQ(grid->inputs[0].sha256, "2d711642b726b04401627ca9fbac32f5c8530fb1903cc4db02258717921a4881");
    EXPECT_EQ(p.logs().at(0).size, 1u);
    // The grid run's map is its map's first version; the failed run has no outputs.
    ASSERT_NE(p.map("grid-0002"), nullptr);
    EXPECT_EQ(p.map("grid-0002")->current().operation, "mapping");
    EXPECT_TRUE(p.run("0003")->outputs.empty());
    EXPECT_EQ(p.run("0003")->error, "no LaserScan topic");
  }
  EXPECT_EQ(core::readFile(dir.file("old/project.v1.json")), kFormat1);
  const auto j = nlohmann::json::parse(core::readFile(dir.file("old/project.json")));
  EXPECT_EQ(j["format_version"], 2);
  EXPECT_EQ(j["maps"].size(), 1u);
  EXPECT_EQ(Project::open(dir.file("old")).openedFormatVersion(), 2);
}
