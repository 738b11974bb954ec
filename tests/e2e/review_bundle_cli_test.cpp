// End-to-end: the merged map of the before/after-blast pair reviewed, edited, signed and
// exported as a vehicle bundle through the CLI; the bundle verifies with the right key only,
// a changed byte fails it, an unsigned version is refused unless forced, and localization
// replays on the bundle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "tests/e2e/run_command.hpp"
#include "tests/support/sample_logs.hpp"
#include "tests/support/temp_dir.hpp"

using adit::test::quote;
using adit::test::runAdit;
using nlohmann::json;

namespace {

class ReviewBundleCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    before_ = new std::string(adit::test::sampleLog("rp_blast_before"));
    after_ = new std::string(adit::test::sampleLog("rp_blast_after"));
    dir_ = new adit::test::TempDir;
    ::setenv("ADIT_CONFIG_DIR", dir_->file("config").c_str(), 1);  // the test's own keys
    proj_ = new std::string(dir_->file("zone.adit"));
    const double sx = 49.5, sy = 60, t = 3 * M_PI / 180, c = std::cos(t), s = std::sin(t);
    const std::string guess =
        std::to_string(sx - (c * sx - s * sy) + 0.6) + "," + std::to_string(sy - (s * sx + c * sy) - 0.4) + ",3";
    for (const std::string& args : std::vector<std::string>{
             "project create " + quote(dir_->file("zone")), "keys create site", "keys create other",
             "grid " + quote(*before_ + "/log.bag") + " --trajectory " + quote(*before_ + "/truth_front_body.tum") +
                 " --project " + quote(*proj_) + " --map-id zone",
             "grid " + quote(*after_ + "/log.bag") + " --trajectory " + quote(*after_ + "/truth_front_body.tum") +
                 " --project " + quote(*proj_),
             "merge --update " + quote(*proj_ + "/runs/0002-grid/map.yaml") + " --initial=" + guess + " --project " +
                 quote(*proj_) + " --map-id zone"}) {
      const auto r = runAdit(args);
      ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    }
  }
  static void TearDownTestSuite() {
    delete proj_;
    delete dir_;
    delete after_;
    delete before_;
  }
  static json reviewOf(const std::string& version) {
    const auto r = runAdit("review " + quote(*proj_) + " --version " + version + " --json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(r.out);
  }
  static std::string* before_;
  static std::string* after_;
  static std::string* proj_;
  static adit::test::TempDir* dir_;
};
std::string* ReviewBundleCli::before_ = nullptr;
std::string* ReviewBundleCli::after_ = nullptr;
std::string* ReviewBundleCli::proj_ = nullptr;
adit::test::TempDir* ReviewBundleCli::dir_ = nullptr;

}  // namespace

TEST_F(ReviewBundleCli, AReviewedEditedSignedVersionBecomesABundleThatVerifiesAndReplays) {
  // The merged version's findings, recorded as a run.
  const json v2 = reviewOf("zone@v0002");
  EXPECT_EQ(v2["map"], "zone");
  EXPECT_EQ(v2["findings_run"], "0004");
  // An unsigned version is refused, unless forced (and then the bundle says so).
  auto r = runAdit("bundle export " + quote(*proj_) + " --version zone@v0002 --key site --out " +
                   quote(dir_->file("v2.aditbundle")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("has no signed review"), std::string::npos) << r.err;
  r = runAdit("bundle export " + quote(*proj_) + " --version zone@v0002 --key site --force --out " +
              quote(dir_->file("v2.aditbundle")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(runAdit("bundle show " + quote(dir_->file("v2.aditbundle"))).out.find("NOT signed (export forced)"),
            std::string::npos);

  // Erase the first speckle finding: the next version, and the finding fixed.
  const auto speckle =
      std::find_if(v2["findings"].begin(), v2["findings"].end(), [](const json& f) { return f["kind"] == "speckle"; });
  ASSERT_NE(speckle, v2["findings"].end()) << v2.dump(2);
  const json& b = (*speckle)["bbox"];
  const double x0 = b["x_min"].get<double>() - 0.05, y0 = b["y_min"].get<double>() - 0.05;
  const double x1 = b["x_max"].get<double>() + 0.05, y1 = b["y_max"].get<double>() + 0.05;
  const json edits = {{"edits",
                       {{{"op", "erase"},
                         {"polygon", {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}},
                         {"fixes", {(*speckle)["id"]}},
                         {"note", "a speck of dust on the 2D LiDAR"}}}}};
  adit::core::writeFileAtomic(dir_->file("edits.json"), edits.dump());
  r = runAdit("review " + quote(*proj_) + " --version zone@v0002 --apply-edits " + quote(dir_->file("edits.json")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("new version zone@v0003"), std::string::npos) << r.out;
  const json fixed = reviewOf("zone@v0002");
  for (const json& f : fixed["findings"]) {
    if (f["id"] == (*speckle)["id"]) {
      EXPECT_EQ(f["status"], "fixed") << f;
    }
  }
  const json project = json::parse(adit::core::readFile(*proj_ + "/project.json"));
  const json& v3 = project["maps"][0]["versions"][2];
  EXPECT_EQ(v3["operation"], "edit");
  EXPECT_EQ(v3["parent"], "v0002");

  // The edited version: reviewed, its open blocking findings accepted, signed, exported.
  const json review3 = reviewOf("zone@v0003");
  for (const json& f : review3["findings"]) {
    if (f["severity"] != "blocking") continue;
    ASSERT_EQ(runAdit("review " + quote(*proj_) + " --version zone@v0003 --set " + f["id"].get<std::string>() +
                      " accepted --note 'checked on site'")
                  .exit_code,
              0);
  }
  r = runAdit("review " + quote(*proj_) +
              " --version zone@v0003 --sign --name 'A. Engineer' --role surveyor "
              "--statement 'fit for operation'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("signed by A. Engineer (surveyor)"), std::string::npos) << r.out;
  const std::string bundle = dir_->file("v3.aditbundle");
  r = runAdit("bundle export " + quote(*proj_) + " --version zone@v0003 --key site --out " + quote(bundle));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = runAdit("bundle verify " + quote(bundle) + " --key site");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("review: signed by A. Engineer (surveyor)"), std::string::npos) << r.out;
  // Another key, or one changed byte, and the bundle is refused with the reason.
  r = runAdit("bundle verify " + quote(bundle) + " --key other");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not the trusted key"), std::string::npos) << r.err;
  std::string bytes = adit::core::readFile(bundle);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10);
  adit::core::writeFileAtomic(dir_->file("changed.aditbundle"), bytes);
  r = runAdit("bundle verify " + quote(dir_->file("changed.aditbundle")) + " --key site");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("changed.aditbundle"), std::string::npos) << r.err;
  // The vehicle's replay: AMCL on the bundle's map and parameters.
  r = runAdit("localize " + quote(*after_ + "/log.bag") + " --bundle " + quote(bundle) + " --bundle-key site " +
              "--initial-pose-from " + quote(*after_) + " --truth " + quote(*after_) + " --out " +
              quote(dir_->file("replay")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json loc = json::parse(adit::core::readFile(dir_->file("replay/localize.json")));
  EXPECT_LT(loc["accuracy"]["tracking_position_rmse_m"].get<double>(), 0.1);
  r = runAdit("localize " + quote(*after_ + "/log.bag") + " --bundle " + quote(bundle) + " --bundle-key other --out " +
              quote(dir_->file("replay-other")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(dir_->file("replay-other")));
}

TEST_F(ReviewBundleCli, ZonesAreVersionedAndABadZoneFileIsNamed) {
  adit::core::writeFileAtomic(dir_->file("bad.json"), R"({"zones": [{"type": "wall", "polygon": []}]})");
  auto r = runAdit("zones " + quote(*proj_) + " --map zone --import " + quote(dir_->file("bad.json")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.json: zones[0].type: 'wall' is not a zone type"), std::string::npos) << r.err;
  const std::string zones = std::string(ADIT_SOURCE_DIR) + "/sample_logs/zones/zone_n3.json";
  ASSERT_EQ(runAdit("zones " + quote(*proj_) + " --map zone --import " + quote(zones)).exit_code, 0);
  ASSERT_EQ(runAdit("zones " + quote(*proj_) + " --map zone --import " + quote(zones)).exit_code, 0);  // unchanged
  r = runAdit("zones " + quote(*proj_) + " --map zone --list --masks " + quote(dir_->file("masks")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("z0001"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("z0002"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir_->file("masks/speed_mask.yaml")));
}
