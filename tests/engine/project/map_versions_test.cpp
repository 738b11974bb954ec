// Map versions: a grid run makes a map's first version, a merge the next one with its
// parent, a restore or a remap a new one; nothing is ever rewritten. Provenance resolves a
// merged map back to the hashes of the logs it came from.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/sha256.hpp"
#include "engine/project/project.hpp"
#include "engine/project/provenance.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
using project::Project;
using project::RunOutcome;
using project::RunStatus;
namespace fs = std::filesystem;

namespace {

void writeMap(const std::string& yaml, const std::string& cells) {
  const fs::path p(yaml);
  test::writeText(p.parent_path() / (p.stem().string() + ".pgm"), "P5\n1 1\n255\n" + cells);
  test::writeText(yaml, "image: " + p.stem().string() +
                            ".pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                            "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
}

// A run of `step` that "wrote" the given files, finished as succeeded.
std::string fakeRun(Project& p, const std::string& step, const std::vector<std::pair<std::string, std::string>>& in,
                    const std::vector<std::string>& files, const std::function<void(const std::string&)>& write,
                    const std::string& mapId = "", const std::string& details = "") {
  const auto r = p.beginRun(step, "{}\n", in, files);
  fs::create_directories(p.outputFolder(r));
  write(p.outputFolder(r));
  p.finishRun(r.id, RunOutcome{RunStatus::Succeeded, "", "", 1.0, details}, mapId);
  return r.id;
}

// simulate (two logs) -> grid of each -> merge of the second into the first.
struct Zone {
  test::TempDir dir;
  Project p = Project::create(dir.file("zone"), "zone");
  std::string before, after, gridA, gridB, merged;
  Zone() {
    const auto simulate = [&](const std::string& cells) {
      return fakeRun(p, "simulate", {}, {}, [&](const std::string& out) {
        test::writeText(out + "/log.bag", "bag " + cells);
        test::writeText(out + "/truth_front_body.tum", "0 0 0 0 0 0 0 1\n");
        test::writeText(out + "/manifest.json", "{}");
      });
    };
    before = p.outputFolder(*p.run(simulate("a")));
    after = p.outputFolder(*p.run(simulate("b")));
    const auto grid = [&](const std::string& sim, const std::string& cells, const std::string& id) {
      return fakeRun(
          p, "grid", {{"log", sim + "/log.bag"}, {"trajectory", sim + "/truth_front_body.tum"}}, {"log", "trajectory"},
          [&](const std::string& out) { writeMap(out + "/map.yaml", cells); }, id);
    };
    gridA = p.outputFolder(*p.run(grid(before, "A", "zone"))) + "/map.yaml";
    gridB = p.outputFolder(*p.run(grid(after, "B", ""))) + "/map.yaml";
    merged =
        p.outputFolder(*p.run(fakeRun(
            p, "merge", {{"base", gridA}, {"update", gridB}, {"initial", "0.6,-0.4,3"}}, {"base", "update"},
            [&](const std::string& out) { writeMap(out + "/map.yaml", "C"); }, "", R"({"transform": {"x": 0.1}})"))) +
        "/map.yaml";
  }
};

}  // namespace

TEST(MapVersions, AGridRunMakesAMapAndAMergeItsNextVersionWithItsParentAndTransform) {
  Zone z;
  const project::MapRecord* zone = z.p.map("zone");
  ASSERT_NE(zone, nullptr);
  ASSERT_EQ(zone->versions.size(), 2u);
  EXPECT_EQ(zone->versions[0].id, "v0001");
  EXPECT_EQ(zone->versions[0].operation, "mapping");
  EXPECT_EQ(zone->versions[1].operation, "merge");
  EXPECT_EQ(zone->versions[1].parent, "v0001");
  EXPECT_EQ(zone->versions[1].details, R"({"transform":{"x":0.1}})");
  EXPECT_EQ(z.p.absolutePath(zone->current().path), fs::weakly_canonical(z.merged).string());
  // The update drive's grid is a map of its own, named after its run.
  EXPECT_NE(z.p.map("grid-0004"), nullptr);
  EXPECT_EQ(z.p.mapVersionOf(z.gridB)->first->id, "grid-0004");
}

TEST(MapVersions, RestoringAndRemappingAddVersionsAndSurviveReopening) {
  Zone z;
  const std::string restored = z.p.restoreMapVersion("zone", "v0001").id;
  EXPECT_EQ(restored, "v0003");
  EXPECT_EQ(z.p.map("zone")->current().operation, "restore");
  EXPECT_EQ(z.p.map("zone")->current().parent, "v0002");
  EXPECT_EQ(z.p.map("zone")->current().path, z.p.map("zone")->versions[0].path);
  // A full new grid under the same map id is a remap: a fresh chain.
  fakeRun(
      z.p, "grid", {{"log", z.after + "/log.bag"}}, {"log"},
      [&](const std::string& out) { writeMap(out + "/map.yaml", "R"); }, "zone");
  EXPECT_EQ(z.p.map("zone")->current().operation, "remap");
  EXPECT_EQ(z.p.map("zone")->current().parent, "");
  EXPECT_NE(test::errorOf([&] { z.p.restoreMapVersion("zone", "v0099"); }).find("has no version v0099"),
            std::string::npos);
  z.p.save();
  const std::string folder = z.p.folder();
  z.p = Project::create(z.dir.file("other"), "other");  // lets go of the lock
  const Project back = Project::open(folder);
  EXPECT_EQ(back.map("zone")->versions.size(), 4u);
  EXPECT_EQ(back.map("zone")->versions[2].details, R"({"restored_from":"v0001"})");
}

TEST(MapVersions, AMapFromOutsideIsCopiedInAsItsOwnVersion) {
  Zone z;
  writeMap(z.dir.file("surveyed.yaml"), "S");
  const project::MapVersion& v = z.p.importMap("survey", z.dir.file("surveyed.yaml"));
  EXPECT_EQ(v.operation, "import");
  EXPECT_EQ(v.path, "maps/survey/v0001/surveyed.yaml");
  EXPECT_TRUE(fs::exists(z.p.folder() + "/maps/survey/v0001/surveyed.pgm"));
}

TEST(Provenance, TheMergedMapResolvesToTheHashesOfBothLogs) {
  Zone z;
  const project::ProvenanceNode n = project::provenanceOf(z.p, z.merged);
  EXPECT_EQ(n.step, "merge");
  ASSERT_EQ(n.inputs.size(), 3u);
  EXPECT_EQ(n.inputs[0].input, "base");
  EXPECT_EQ(n.inputs[0].step, "grid");
  EXPECT_TRUE(n.inputs[2].is_value);
  const std::vector<std::string> logs = project::logHashesOf(n);
  EXPECT_EQ(logs, (std::vector<std::string>{core::sha256Hex("bag a"), core::sha256Hex("bag b")}));
  EXPECT_EQ(z.p.logs().size(), 2u);
  // The same through the map version's name.
  EXPECT_EQ(project::logHashesOf(project::provenanceOf(z.p, "zone@v0002")), logs);
  const std::string text = project::provenanceText(n);
  EXPECT_NE(text.find("base: runs/0003-grid/map.yaml"), std::string::npos) << text;
  EXPECT_NE(text.find("[log]"), std::string::npos) << text;
}

TEST(Provenance, AFileThatNoRunWroteIsNamedAsSuch) {
  Zone z;
  test::writeText(z.dir.file("stray.tum"), "7 1 2 3 0 0 0 1\n");  // no run wrote these bytes
  EXPECT_NE(test::errorOf([&] { project::provenanceOf(z.p, z.dir.file("stray.tum")); }).find("was neither written"),
            std::string::npos);
}
