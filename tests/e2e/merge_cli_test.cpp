// End-to-end: `adit merge` on map_server files: an update map of a blasted heading, drawn
// in the update drive's own frame, merged into the base map from a guess 0.8 m / 4 degrees
// off; versions, restore, refusal and every bad input with its exit code.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/merge/regrid.hpp"
#include "tests/e2e/run_command.hpp"
#include "tests/engine/merge/paint.hpp"
#include "tests/support/temp_dir.hpp"

using adit::test::quote;
using adit::test::runAdit;
namespace fs = std::filesystem;
using namespace adit;

namespace {

// Drifts at y 1-6, 13-18, 25-30 and rooms at x 1-6, 17-22, 33-38 (pillars 11 m x 7 m); after
// the blast, the room at x 17-22 reaches y = 35.
const std::vector<test::Rect> kBefore = {{1, 1, 39, 6}, {1, 13, 39, 18}, {1, 25, 39, 30},
                                         {1, 1, 6, 30}, {17, 1, 22, 30}, {33, 1, 38, 30}};
const core::Pose2 kStart(19.5, 20, M_PI / 2);  // the update drive's start in A: B's frame

class MergeCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    io::writeGridMap(dir_->file("A.yaml"), test::paintRooms(kBefore, 40, 38));
    auto after = kBefore;
    after.push_back({17, 29, 22, 35});
    io::writeGridMap(dir_->file("B.yaml"), update(test::paintRooms(after, 40, 38), 0.05));
    io::writeGridMap(dir_->file("B7.yaml"), update(test::paintRooms(after, 40, 38), 0.07));
  }
  static void TearDownTestSuite() { delete dir_; }
  // What the update drive saw (within 11 m of the heading's old face), in its own frame.
  static core::GridMap update(core::GridMap m, double res) {
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x)
        if (std::hypot((x + 0.5) * m.resolution - 19.5, (y + 0.5) * m.resolution - 29) > 11)
          m.at(x, y) = core::GridMap::kUnknown;
    const merge::Frame f{res, -12, -12, static_cast<int>(30 / res), static_cast<int>(24 / res)};
    return merge::resample(m, kStart.inverse(), f, merge::CellClassifier{merge::CellParams{}});
  }
  static nlohmann::json json(const std::string& path) { return nlohmann::json::parse(core::readFile(path)); }
  static std::string guess() { return "--initial=" + std::to_string(19.5 + 0.8) + ",19.6,94"; }
  static test::TempDir* dir_;
};
test::TempDir* MergeCli::dir_ = nullptr;

}  // namespace

TEST_F(MergeCli, MergesTheBlastedHeadingWritesTheReportsAndKeepsA) {
  const std::string a = dir_->file("A.yaml"), aPgm = core::readFile(dir_->file("A.pgm")), out = dir_->file("m1");
  const std::string aYaml = core::readFile(a);
  const auto r = runAdit("merge --base " + quote(a) + " --update " + quote(dir_->file("B.yaml")) + " " + guess() +
                         " --out " + quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("new version v0002 (parent v0001)"), std::string::npos) << r.out;
  for (const char* f : {"map.yaml", "map.pgm", "diff.json", "changes.png", "versions.json", "versions/v0001/map.yaml",
                        "versions/v0002/map.yaml", "versions/v0002/update.yaml", "versions/v0002/diff.json",
                        "versions/v0002/changes.png", "versions/v0002/version.json"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  const auto d = json(out + "/diff.json");
  EXPECT_FALSE(d["refused"].get<bool>());
  const auto& t = d["alignment"]["transform"];
  EXPECT_NEAR(t["x"].get<double>(), kStart.x, 0.05);
  EXPECT_NEAR(t["y"].get<double>(), kStart.y, 0.05);
  EXPECT_NEAR(t["yaw_deg"].get<double>(), 90, 0.2);
  ASSERT_EQ(d["diff"]["regions"].size(), 1u) << d["diff"].dump();
  const auto& g = d["diff"]["regions"][0];
  EXPECT_NEAR(g["area_m2"].get<double>(), 5 * 5 + 0.6, 2.0);  // 5 m x 5 m new ground plus walls
  EXPECT_NEAR(g["bbox"]["y_max"].get<double>(), 35.05, 0.15);
  EXPECT_NEAR(g["bbox"]["x_min"].get<double>(), 16.95, 0.15);
  EXPECT_GT(d["overlap"]["wall_omega"].get<double>(), 0.9);
  EXPECT_GT(d["overlap"]["omega"].get<double>(), 0.98);
  EXPECT_EQ(d["merge"]["kept_cells_differing_from_base"].get<int>(), 0);
  EXPECT_EQ(d["version"]["id"], "v0002");
  // A is untouched and v0001 is A.
  EXPECT_EQ(core::readFile(a), aYaml);
  EXPECT_EQ(core::readFile(dir_->file("A.pgm")), aPgm);
  EXPECT_EQ(core::readFile(out + "/versions/v0001/map.pgm"), aPgm);
  // The merged map has the new heading.
  const core::GridMap c = io::readGridMap(out + "/map.yaml").map;
  const int hx = static_cast<int>((19.5 - c.origin.x) / c.resolution),
            hy = static_cast<int>((33 - c.origin.y) / c.resolution);
  EXPECT_EQ(c.at(hx, hy), 0);
}

TEST_F(MergeCli, VersionsContinueListAndRestoreWithoutOverwriting) {
  const std::string out = dir_->file("m2");
  ASSERT_EQ(runAdit("merge --base " + quote(dir_->file("A.yaml")) + " --update " + quote(dir_->file("B.yaml")) + " " +
                    guess() + " --out " + quote(out))
                .exit_code,
            0);
  const std::string v2 = core::readFile(out + "/versions/v0002/map.pgm");
  // The same update again on the current version (no --base): v0003, nothing new changed.
  auto r = runAdit("merge --update " + quote(dir_->file("B.yaml")) + " " + guess() + " --out " + quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("v0003 (parent v0002)"), std::string::npos) << r.out;
  EXPECT_EQ(json(out + "/diff.json")["diff"]["regions"].size(), 0u);
  r = runAdit("merge --out " + quote(out) + " --restore v0001");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("v0004 (restore)"), std::string::npos) << r.out;
  EXPECT_EQ(core::readFile(out + "/map.pgm"), core::readFile(out + "/versions/v0001/map.pgm"));
  EXPECT_EQ(core::readFile(out + "/versions/v0002/map.pgm"), v2);
  r = runAdit("merge --out " + quote(out) + " --list");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("v0004  restore of v0003"), std::string::npos) << r.out;
  r = runAdit("merge --out " + quote(out) + " --remap " + quote(dir_->file("A.yaml")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("v0005 (remap)"), std::string::npos) << r.out;
  // A different --base than the current version is refused as bad input.
  r = runAdit("merge --base " + quote(dir_->file("B.yaml")) + " --update " + quote(dir_->file("B.yaml")) + " --out " +
              quote(out));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is not the current version v0005"), std::string::npos) << r.err;
  r = runAdit("merge --out " + quote(out) + " --restore v0042");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("v0042"), std::string::npos) << r.err;
}

TEST_F(MergeCli, ATenMetreErrorIsRefusedAndNothingIsMerged) {
  const std::string out = dir_->file("m3");
  const auto r = runAdit("merge --base " + quote(dir_->file("A.yaml")) + " --update " + quote(dir_->file("B.yaml")) +
                         " --initial=29.5,20,90 --out " + quote(out));
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.err.find("merge refused"), std::string::npos) << r.err;
  const auto d = json(out + "/diff.json");
  EXPECT_TRUE(d["refused"].get<bool>());
  EXPECT_FALSE(d["reason"].get<std::string>().empty());
  EXPECT_FALSE(fs::exists(out + "/versions"));
  EXPECT_FALSE(fs::exists(out + "/map.yaml"));
}

// After looking at a refused merge an engineer may accept it: the version records that it was
// refused, why, the numbers, and the reason given.
TEST_F(MergeCli, ARefusedMergeAcceptedByHandIsRecordedWithTheRefusalAndItsNumbers) {
  const std::string out = dir_->file("m3-accepted");
  const auto r = runAdit("merge --base " + quote(dir_->file("A.yaml")) + " --update " + quote(dir_->file("B.yaml")) +
                         " --initial=29.5,20,90 --out " + quote(out) + " --accept " +
                         quote("checked against the survey: the new heading is right"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("accepted although refused"), std::string::npos) << r.out;
  const auto v = json(out + "/versions/v0002/version.json");
  const auto& a = v["details"]["accepted_refusal"];
  ASSERT_TRUE(a.is_object()) << v.dump(2);
  EXPECT_EQ(a["reason_accepted"], "checked against the survey: the new heading is right");
  EXPECT_FALSE(a["refusal"].get<std::string>().empty());
  EXPECT_TRUE(a["correlation"].is_number());
  EXPECT_TRUE(a["wall_omega"].is_number());
  EXPECT_TRUE(fs::exists(out + "/map.yaml"));
  // Without --accept the same merge stays refused (the test above).
}

TEST_F(MergeCli, ResolutionsThatDoNotDivideAreReGriddedAndSaySo) {
  const std::string out = dir_->file("m4");
  const auto r = runAdit("merge --base " + quote(dir_->file("A.yaml")) + " --update " + quote(dir_->file("B7.yaml")) +
                         " " + guess() + " --out " + quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("do not divide"), std::string::npos) << r.out;
  EXPECT_NE(json(out + "/diff.json")["notes"][0].get<std::string>().find("re-gridded"), std::string::npos);
  EXPECT_DOUBLE_EQ(io::readGridMap(out + "/map.yaml").map.resolution, 0.05);
}

TEST_F(MergeCli, BadInputIsExitOneNamingTheFileAndUsageErrorsExitTwo) {
  const std::string a = dir_->file("A.yaml"), b = dir_->file("B.yaml");
  // A YAML pointing to a missing image.
  test::writeText(dir_->file("lost.yaml"),
                  "image: nowhere.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                  "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  auto r = runAdit("merge --base " + quote(a) + " --update " + quote(dir_->file("lost.yaml")) + " --out " +
                   quote(dir_->file("bad1")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nowhere.pgm"), std::string::npos) << r.err;
  // An update with no occupied cells.
  core::GridMap empty = io::readGridMap(b).map;
  for (auto& v : empty.cells)
    if (v == 100) v = 0;
  io::writeGridMap(dir_->file("nowalls.yaml"), empty);
  r = runAdit("merge --base " + quote(a) + " --update " + quote(dir_->file("nowalls.yaml")) + " --out " +
              quote(dir_->file("bad2")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nowalls.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0 occupied cells"), std::string::npos) << r.err;
  // An update placed entirely outside the base.
  r = runAdit("merge --base " + quote(a) + " --update " + quote(b) + " --initial=500,0,0 --out " +
              quote(dir_->file("bad3")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("entirely outside"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_->file("bad3/versions")));
  // Usage errors.
  EXPECT_EQ(runAdit("merge --base " + quote(a) + " --update " + quote(b) + " --initial=1,2 --out x").exit_code, 2);
  EXPECT_EQ(runAdit("merge --base " + quote(a) + " --out " + quote(dir_->file("bad4"))).exit_code, 2);
  EXPECT_EQ(runAdit("merge --update " + quote(b) + " --out " + quote(dir_->file("bad5"))).exit_code, 2);
  EXPECT_EQ(runAdit("merge --help").exit_code, 0);
}
