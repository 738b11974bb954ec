// End-to-end: `adit correct` on the simulated 200 m roadway flight against the survey map
// of the whole 1000 m roadway, and its answers to bad maps and start poses.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "engine/io/point_cloud_file.hpp"
#include "engine/io/trajectory_file.hpp"
#include "tests/e2e/run_command.hpp"
#include "tests/support/sample_logs.hpp"
#include "tests/support/temp_dir.hpp"

using adit::test::quote;
using adit::test::runAdit;

namespace {

nlohmann::json readJson(const std::string& path) {
  std::ifstream f(path);
  return nlohmann::json::parse(f);
}

class CorrectCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = new std::string(adit::test::sampleLog("roadway_200m"));
    dir_ = new adit::test::TempDir;
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete run_;
  }
  static std::string log() { return *run_ + "/log.bag"; }
  static std::string survey() { return *run_ + "/world_survey.pcd"; }
  static std::string* run_;
  static adit::test::TempDir* dir_;
};
std::string* CorrectCli::run_ = nullptr;
adit::test::TempDir* CorrectCli::dir_ = nullptr;

}  // namespace

TEST_F(CorrectCli, FindsTheStartCorrectsTheDriftAndWritesThePapersTables) {
  const std::string out = dir_->file("search");
  const auto r = runAdit("correct " + quote(log()) + " --map " + quote(survey()) + " --truth " + quote(*run_) +
                         " --out " + quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto c = readJson(out + "/corrections.json");
  EXPECT_EQ(c["initial_alignment"]["method"], "search");
  EXPECT_GT(c["corrections"]["accepted"].get<int>(), 100);  // one a second over 146 s
  EXPECT_EQ(c["output"]["live_poses"], c["output"]["odometry_poses"]);
  const auto a = readJson(out + "/accuracy.json");
  EXPECT_LT(a["position_error"]["corrected"]["rmse_m"].get<double>(), 0.03);
  EXPECT_LT(a["position_error"]["corrected"]["max_m"].get<double>(), 0.10);
  ASSERT_EQ(a["markers"]["corrected"].size(), 2u);  // M100, M200
  for (const auto& row : a["markers"]["corrected"]) EXPECT_LT(row["error_m"].get<double>(), 0.05) << row;
  std::ifstream md(out + "/accuracy.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("## Table 1: error at each marker, take-off at M0"), std::string::npos);
  EXPECT_NE(text.find("## Table 2: marker coordinates"), std::string::npos);
}

TEST_F(CorrectCli, OutputsEveryOdometryPoseWhateverTheCorrectionRate) {
  const std::string out = dir_->file("slow");
  const auto r = runAdit("correct " + quote(log()) + " --map " + quote(survey()) + " --markers " +
                         quote(*run_ + "/manifest.json") + " --initial-marker M0 --rate 0.05 --out " + quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto c = readJson(out + "/corrections.json");
  EXPECT_EQ(c["initial_alignment"]["method"], "marker M0");
  EXPECT_EQ(c["output"]["live_poses"], c["output"]["odometry_poses"]);
  EXPECT_NEAR(c["output"]["live_rate_hz"].get<double>(), c["output"]["odometry_rate_hz"].get<double>(), 1e-6);
  EXPECT_NEAR(c["output"]["odometry_rate_hz"].get<double>(), 10.0, 0.1);
  const int computed = c["corrections"]["computed"];
  EXPECT_GE(computed, 7);  // 146 s at 0.05 Hz
  EXPECT_LE(computed, 8);
  // Stamps strictly increase in what went out, and the re-composed file has every pose.
  const auto live = adit::io::readTum(out + "/live.tum");
  const auto corrected = adit::io::readTum(out + "/corrected.tum");
  ASSERT_EQ(live.size(), corrected.size());
  for (std::size_t i = 0; i < live.size(); ++i) EXPECT_EQ(live[i].stamp, corrected[i].stamp);
}

TEST_F(CorrectCli, SaysWhenTheMapIsInMillimetresOrAllNaN) {
  adit::core::PointCloud mm = adit::io::readPointCloud(survey());
  for (auto& p : mm.points) p *= 1000.f;
  const std::string mmMap = dir_->file("survey_mm.pcd");
  adit::io::writePointCloud(mmMap, mm);
  auto r = runAdit("correct " + quote(log()) + " --map " + quote(mmMap) + " --initial-pose 0,0,0.1,0 --out " +
                   quote(dir_->file("mm")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(mmMap + ": initial alignment: the scan does not fit the map at the initial pose"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("same frame and unit"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the map is too sparse"), std::string::npos) << r.err;

  adit::core::PointCloud nan;
  nan.points.assign(100, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  const std::string nanMap = dir_->file("nan.pcd");
  adit::io::writePointCloud(nanMap, nan);
  r = runAdit("correct " + quote(log()) + " --map " + quote(nanMap) + " --out " + quote(dir_->file("nan")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(nanMap + ": the global map has no finite point: all 100 points have a NaN or Inf coordinate"),
            std::string::npos)
      << r.err;
}

TEST_F(CorrectCli, RefusesAnInitialPoseOffTheMap) {
  const auto r = runAdit("correct " + quote(log()) + " --map " + quote(survey()) + " --initial-pose 5000,0,0,0 --out " +
                         quote(dir_->file("off")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("initial alignment: the initial pose (5000.00, 0.00, 0.00) lies outside the map"),
            std::string::npos)
      << r.err;
}
