// End-to-end: `adit eval` on trajectory files and on a simulator-style run folder,
// checking the summary, the report files and the exit codes of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "engine/core/atomic_file.hpp"
#include "engine/io/trajectory_file.hpp"
#include "tests/e2e/run_command.hpp"
#include "tests/support/temp_dir.hpp"

using adit::test::quote;
using adit::test::runAdit;
namespace fs = std::filesystem;
using namespace adit;

namespace {

/// A 1000 m straight flight along x at 1.5 m/s (10 Hz), 1.5 m above the floor, with the
/// reported chainage scaled by `scale` (drift) and, for a LIO-style estimate, starting at
/// the identity instead of at the take-off pose.
core::Trajectory flight(double scale, bool lio_frame, double t0 = 1000) {
  core::Trajectory t;
  for (int i = 0; i <= 6667; ++i) {
    const double s = 1000.0 * i / 6667;
    const double x = scale * s;
    t.push_back({core::Stamp::fromSeconds(t0 + 0.1 * i),
                 lio_frame ? core::makePose3(x, 0, 0, 0, 0, 0) : core::makePose3(x, 0, 1.5, 0, 0, 0)});
  }
  return t;
}

std::string manifestWithMarkers() {
  std::string m = R"({"format": "adit-simulation-manifest/1", "ground_truth": {"files": ["truth_base_link.tum"]},
  "markers": [)";
  for (int d = 0; d <= 1000; d += 100)
    m += (d ? ", " : "") + std::string("{\"id\": \"M") + std::to_string(d) +
         "\", \"distance_m\": " + std::to_string(d) + ", \"position\": [" + std::to_string(d) + ", 0, 0]}";
  return m + "]}\n";
}

class EvalCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    fs::create_directories(dir_->file("run"));
    io::writeTum(dir_->file("run/truth_base_link.tum"), flight(1.0, false));
    test::writeText(dir_->file("run/manifest.json"), manifestWithMarkers());
    io::writeTum(dir_->file("lio.tum"), flight(1.001, true));
  }
  static void TearDownTestSuite() { delete dir_; }
  static test::TempDir* dir_;
};
test::TempDir* EvalCli::dir_ = nullptr;

}  // namespace

TEST_F(EvalCli, WritesJsonAndMarkdownAndPrintsTheApeOfARigidlyMovedEstimate) {
  // The estimate is a curved reference moved by 90 deg about z and shifted: SE(3)
  // alignment undoes the move and APE is 0.
  std::vector<core::StampedPose> ref, moved;
  const core::Pose3 T = core::makePose3(3, -4, 1, 0, 0, M_PI / 2);
  for (int i = 0; i < 500; ++i) {
    const double a = 0.01 * i;
    const core::Pose3 p = core::makePose3(30 * std::sin(a), 30 * (1 - std::cos(a)), 0.01 * i, 0, 0, a);
    ref.push_back({core::Stamp::fromSeconds(20 + 0.1 * i), p});
    moved.push_back({core::Stamp::fromSeconds(20 + 0.1 * i + 0.002), T * p});
  }
  const std::string refFile = dir_->file("curve.tum");
  io::writeTum(refFile, core::Trajectory(ref));
  const std::string est = dir_->file("moved.tum"), out = dir_->file("eval-se3");
  io::writeTum(est, core::Trajectory(moved));
  const auto r = runAdit("eval --ref " + quote(refFile) + " --est " + quote(est) + " --align se3 --out " + quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("associated 500 of 500"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("APE translation: rmse 0.0000 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("RPE translation (delta 1 frames)"), std::string::npos) << r.out;
  EXPECT_NE(core::readFile(out + "/eval.json").find("\"format\": \"adit-eval\""), std::string::npos);
  EXPECT_NE(core::readFile(out + "/eval.md").find("## APE"), std::string::npos);
}

TEST_F(EvalCli, OnARunFolderItUsesTheTruthAndTheManifestMarkers) {
  const std::string out = dir_->file("eval-run");
  const auto r = runAdit("eval --ref " + quote(dir_->file("run")) + " --est " + quote(dir_->file("lio.tum")) +
                         " --align origin --takeoff M0 --out " + quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 1 per mille of drift: one metre ahead at the 1000 m marker.
  EXPECT_NE(r.out.find("accumulated error at M1000 (1000 m from take-off at M0): along +1.000 m"), std::string::npos)
      << r.out;
  const std::string md = core::readFile(out + "/eval.md");
  EXPECT_NE(md.find("| M500 | 500 | +0.500 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Marker coordinates, true and estimated"), std::string::npos) << md;
}

TEST_F(EvalCli, MarkersFromACsvAndRpeInMetres) {
  std::string csv = "id,distance_m,x,y,z\n";
  for (int d = 0; d <= 1000; d += 100)
    csv += "M" + std::to_string(d) + "," + std::to_string(d) + "," + std::to_string(d) + ",0,0\n";
  test::writeText(dir_->file("markers.csv"), csv);
  const std::string out = dir_->file("eval-csv");
  const auto r = runAdit("eval --ref " + quote(dir_->file("run/truth_base_link.tum")) + " --est " +
                         quote(dir_->file("lio.tum")) + " --align origin --rpe-delta 100 --rpe-unit m --markers " +
                         quote(dir_->file("markers.csv")) + " --out " + quote(out) + " --per-pose");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("RPE translation (delta 100 m along the reference): rmse 0.100"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("accumulated error at M1000"), std::string::npos) << r.out;
  EXPECT_NE(core::readFile(out + "/eval.json").find("\"per_pose\""), std::string::npos);
}

TEST_F(EvalCli, TrajectoriesThatDoNotOverlapAreBadInputNamingTheEstimate) {
  const std::string late = dir_->file("late.tum");
  io::writeTum(late, flight(1.0, false, 90000));
  const auto r = runAdit("eval --ref " + quote(dir_->file("run")) + " --est " + quote(late) + " --out " +
                         quote(dir_->file("eval-late")));
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.err.find(late), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("does not overlap in time"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_->file("eval-late/eval.json")));
}

TEST_F(EvalCli, Sim3OnAStraightLineIsBadInputSayingItIsDegenerate) {
  const auto r = runAdit("eval --ref " + quote(dir_->file("run")) + " --est " + quote(dir_->file("lio.tum")) +
                         " --align sim3 --out " + quote(dir_->file("eval-line")));
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.err.find("degenerate"), std::string::npos) << r.err;
}

TEST_F(EvalCli, AnUnknownTakeoffMarkerIsBadInputNamingTheManifest) {
  const auto r = runAdit("eval --ref " + quote(dir_->file("run")) + " --est " + quote(dir_->file("lio.tum")) +
                         " --align origin --takeoff M250 --out " + quote(dir_->file("eval-m250")));
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.err.find("manifest.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("M250"), std::string::npos) << r.err;
}

TEST_F(EvalCli, AnUnknownAlignmentIsAUsageError) {
  const auto r = runAdit("eval --ref " + quote(dir_->file("run")) + " --est " + quote(dir_->file("lio.tum")) +
                         " --align affine --out " + quote(dir_->file("eval-x")));
  EXPECT_EQ(r.exit_code, 2) << r.out;
}
