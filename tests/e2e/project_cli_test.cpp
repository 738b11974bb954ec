// End-to-end: a commissioning project through the CLI on the before/after-blast pair: logs
// added with their SHA-256, both drives gridded into the project, the update merged into map
// "zone" as its next version, the merged map's provenance back to both logs' hashes; a
// second process is refused the project while one holds it; `adit run` gives what the
// step's own command gives.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/core/sha256.hpp"
#include "engine/project/project.hpp"
#include "tests/e2e/run_command.hpp"
#include "tests/support/sample_logs.hpp"
#include "tests/support/temp_dir.hpp"

using adit::test::quote;
using adit::test::runAdit;
namespace fs = std::filesystem;

namespace {

class ProjectCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    before_ = new std::string(adit::test::sampleLog("rp_blast_before"));
    after_ = new std::string(adit::test::sampleLog("rp_blast_after"));
    dir_ = new adit::test::TempDir;
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete after_;
    delete before_;
  }
  static std::string* before_;
  static std::string* after_;
  static adit::test::TempDir* dir_;
};
std::string* ProjectCli::before_ = nullptr;
std::string* ProjectCli::after_ = nullptr;
adit::test::TempDir* ProjectCli::dir_ = nullptr;

// The main job's guess: the simulator frame turned 3 degrees about the update drive's start
// (49.5, 60) and shifted (0.6, -0.4) m.
std::string guess() {
  const double sx = 49.5, sy = 60, t = 3 * M_PI / 180, c = std::cos(t), s = std::sin(t);
  return std::to_string(sx - (c * sx - s * sy) + 0.6) + "," + std::to_string(sy - (s * sx + c * sy) - 0.4) + ",3";
}

}  // namespace

TEST_F(ProjectCli, TheMergedMapsProvenanceResolvesToBothLogsHashes) {
  const std::string p = dir_->file("zone");
  auto r = runAdit("project create " + quote(p) + " --name 'zone N3'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string proj = p + ".adit";
  for (const std::string* log : {before_, after_}) {
    r = runAdit("project add-log " + quote(proj) + " " + quote(*log + "/log.bag"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  r = runAdit("grid " + quote(*before_ + "/log.bag") + " --trajectory " + quote(*before_ + "/truth_front_body.tum") +
              " --project " + quote(proj) + " --map-id zone");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("run 0001 (grid) recorded in"), std::string::npos) << r.out;
  r = runAdit("run grid --input log=" + quote(*after_ + "/log.bag") +
              " --input trajectory=" + quote(*after_ + "/truth_front_body.tum") + " --project " + quote(proj));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The update into map "zone": its base is the map's current version.
  r = runAdit("merge --update " + quote(proj + "/runs/0002-grid/map.yaml") + " --initial=" + guess() + " --project " +
              quote(proj) + " --map-id zone");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const auto j = nlohmann::json::parse(adit::core::readFile(proj + "/project.json"));
  EXPECT_EQ(j["format_version"], 2);
  ASSERT_EQ(j["logs"].size(), 2u);
  EXPECT_EQ(j["logs"][0]["sha256"], adit::core::sha256OfFile(*before_ + "/log.bag"));
  const auto& zone = j["maps"][0];
  EXPECT_EQ(zone["id"], "zone");
  ASSERT_EQ(zone["versions"].size(), 2u);
  EXPECT_EQ(zone["versions"][1]["operation"], "merge");
  EXPECT_EQ(zone["versions"][1]["parent"], "v0001");
  EXPECT_EQ(zone["versions"][1]["run"], "0003");
  // Both grids are in the simulator's frame: the alignment undid the 3-degree guess.
  EXPECT_LT(std::abs(zone["versions"][1]["details"]["transform"]["yaw_deg"].get<double>()), 0.2)
      << zone["versions"][1]["details"];
  EXPECT_EQ(j["runs"][2]["inputs"][0]["name"], "base");
  EXPECT_EQ(j["runs"][2]["inputs"][0]["value"], "runs/0001-grid/map.yaml");

  r = runAdit("project show " + quote(proj) + " --provenance zone@v0002");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string* log : {before_, after_})
    EXPECT_NE(r.out.find(adit::core::sha256OfFile(*log + "/log.bag")), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("base: runs/0001-grid/map.yaml"), std::string::npos) << r.out;
  r = runAdit("project show " + quote(proj));
  EXPECT_NE(r.out.find("v0002  merge of v0001  runs/0003-merge/map.yaml  run 0003  (current)"), std::string::npos)
      << r.out;
}

TEST_F(ProjectCli, ASecondProcessIsToldWhoHoldsTheProjectAndExitsOne) {
  const std::string proj = dir_->file("held");
  const adit::project::Project held = adit::project::Project::create(proj, "held");
  const auto r = runAdit("grid " + quote(*before_ + "/log.bag") + " --trajectory " +
                         quote(*before_ + "/truth_front_body.tum") + " --project " + quote(held.folder()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is locked by PID " + std::to_string(getpid()) + " on "), std::string::npos) << r.err;
  // Reading is not locked out.
  EXPECT_EQ(runAdit("project show " + quote(held.folder())).exit_code, 0);
}

TEST_F(ProjectCli, RunGivesWhatTheStepsOwnCommandGives) {
  const std::string map = *before_ + "/truth_map.yaml";
  const std::string a = dir_->file("check-cmd"), b = dir_->file("check-run");
  ASSERT_EQ(runAdit("mapcheck " + quote(map) + " --truth " + quote(*after_ + "/truth_map.yaml") + " --out " + quote(a))
                .exit_code,
            0);
  const auto r = runAdit("run mapcheck --input map=" + quote(map) +
                         " --input truth=" + quote(*after_ + "/truth_map.yaml") + " --out " + quote(b));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto cmp =
      adit::test::runCommand("python3 " + quote(std::string(ADIT_SOURCE_DIR) + "/tests/support/compare_outputs.py") +
                             " " + quote(a) + " " + quote(b) + " --ignore-file comparison.png");
  EXPECT_EQ(cmp.exit_code, 0) << cmp.out << cmp.err;
  // A name the step does not have, or a malformed value, is a usage error.
  EXPECT_EQ(runAdit("run mapcheck --input mapp=" + quote(map) + " --out " + quote(dir_->file("x"))).exit_code, 2);
  EXPECT_EQ(runAdit("run localize --input initial-pose=1,2 --out x").exit_code, 2);
  const auto list = runAdit("run --list");
  EXPECT_EQ(list.exit_code, 0);
  for (const char* s : {"simulate:", "slam:", "correct:", "grid:", "mapcheck:", "localize:", "merge:", "eval:"})
    EXPECT_NE(list.out.find(s), std::string::npos) << s;
}
