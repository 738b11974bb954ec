#include "engine/eval/eval_report.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;

namespace {

/// A straight 300 m flight with markers every 100 m and an estimate 0.1 m to the left.
eval::EvalReport sampleReport() {
  core::Trajectory ref, est;
  for (int i = 0; i <= 300; ++i) {
    const auto t = core::Stamp::fromSeconds(100 + i);
    ref.push_back({t, core::makePose3(i, 0, 1.5, 0, 0, 0)});
    est.push_back({t, core::makePose3(i, 0.1, 1.5, 0, 0, 0)});
  }
  std::vector<eval::Marker> markers;
  for (int d = 0; d <= 300; d += 100) markers.push_back({"M" + std::to_string(d), double(d), {double(d), 0, 0}});
  eval::EvalReport r;
  r.ref_name = "truth.tum";
  r.est_name = "odometry.tum";
  r.markers_name = "manifest.json";
  r.params.align = "none";
  r.metrics = eval::evaluateTrajectories(ref, est, r.params);
  eval::MarkerTableParams mp;
  mp.origin_align = false;  // keep the constant offset (origin alignment would remove it)
  r.markers = eval::buildMarkerTable(ref, est, markers, "M0", mp);
  return r;
}

}  // namespace

TEST(EvalReport, JsonHoldsEveryStatisticTheAlignmentAndTheMarkerRows) {
  const auto r = sampleReport();
  const auto j = nlohmann::json::parse(eval::reportJson(r));
  EXPECT_EQ(j["format"], "adit-eval");
  EXPECT_EQ(j["format_version"], 1);
  EXPECT_EQ(j["estimate"]["file"], "odometry.tum");
  EXPECT_EQ(j["association"]["pairs"], 301);
  EXPECT_EQ(j["alignment"]["mode"], "none");
  for (const char* k : {"rmse", "mean", "median", "std", "min", "max", "sse", "count"})
    EXPECT_TRUE(j["ape"]["translation_part"].contains(k)) << k;
  EXPECT_NEAR(j["ape"]["translation_part"]["rmse"].get<double>(), 0.1, 1e-9);
  EXPECT_EQ(j["ape"]["rotation_angle"]["unit"], "deg");
  EXPECT_EQ(j["rpe"]["delta_unit"], "frames");
  ASSERT_EQ(j["markers"]["rows"].size(), 3u);
  EXPECT_EQ(j["markers"]["takeoff"], "M0");
  EXPECT_NEAR(j["markers"]["rows"][2]["lateral_m"].get<double>(), 0.1, 1e-9);
  EXPECT_EQ(j["markers"]["accumulated"]["id"], "M300");
  EXPECT_FALSE(j.contains("per_pose"));
  eval::ReportOptions o;
  o.per_pose = true;
  const auto full = nlohmann::json::parse(eval::reportJson(r, o));
  EXPECT_EQ(full["per_pose"]["ape_translation_m"].size(), 301u);
  EXPECT_EQ(full["per_pose"]["stamps"].size(), 301u);
}

TEST(EvalReport, MarkdownHasTheApeRpeAndBothMarkerTables) {
  const std::string md = eval::reportMarkdown(sampleReport());
  EXPECT_NE(md.find("## APE"), std::string::npos) << md;
  EXPECT_NE(md.find("| translation part | m | 0.100000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("## RPE (delta 1 frames"), std::string::npos) << md;
  EXPECT_NE(md.find("take-off at M0"), std::string::npos) << md;
  EXPECT_NE(md.find("| M300 | 300 | +0.000 | +0.100 | +0.000 | 0.100 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Accumulated error at the last marker, M300"), std::string::npos) << md;
  EXPECT_NE(md.find("| M300 | 300.000 | 0.000 | 0.000 | 300.000 | 0.100 | 0.000 | 0.100 |"), std::string::npos) << md;
}

TEST(EvalReport, SummaryGivesApeRmseAndTheAccumulatedMarkerError) {
  const std::string s = eval::reportSummary(sampleReport());
  EXPECT_NE(s.find("APE translation: rmse 0.1000 m"), std::string::npos) << s;
  EXPECT_NE(s.find("accumulated error at M300 (300 m from take-off at M0)"), std::string::npos) << s;
}

TEST(EvalReport, WriteReportsCreatesTheFolderAndBothFiles) {
  test::TempDir dir;
  const std::string out = dir.file("a/b");
  eval::writeReports(out, sampleReport());
  EXPECT_TRUE(std::filesystem::exists(out + "/eval.json"));
  EXPECT_NE(core::readFile(out + "/eval.md").find("# Trajectory evaluation"), std::string::npos);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(out), std::filesystem::directory_iterator{}), 2);
}
