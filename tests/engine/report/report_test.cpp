// The report holds the numbers of each step's own result files, the map versions, reviews and
// bundles, and its page shows them from the template, escaped.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/pipeline/pipeline_run.hpp"
#include "engine/pipeline/recipe.hpp"
#include "engine/report/report_data.hpp"
#include "engine/report/report_html.hpp"
#include "tests/engine/pipeline/room_recipe.hpp"
#include "tests/support/temp_dir.hpp"

namespace adit::report {
namespace {
using nlohmann::json;

struct RoomRun {
  test::TempDir dir;
  project::Project project;
  pipeline::PipelineResult result;
  RoomRun()
      : project(project::Project::create(dir.file("p"), "room")),
        result(pipeline::runPipeline(project, pipeline::loadRecipe(test::writeRoomRecipe(dir)), {})) {}
};

TEST(Report, HoldsTheNumbersOfEachRunsOwnFiles) {
  RoomRun run;
  ASSERT_TRUE(run.result.ok());
  const json r = buildReport(run.project, run.result.state_file);
  EXPECT_EQ(r["format"], kReportFormat);
  EXPECT_TRUE(r["ok"].get<bool>());
  ASSERT_EQ(r["mapchecks"].size(), 2u);
  const json& check = r["mapchecks"][1];
  EXPECT_EQ(check["task"], "check-edited");
  const json own = json::parse(core::readFile(check["folder"].get<std::string>() + "/mapcheck.json"));
  EXPECT_DOUBLE_EQ(check["mapcheck"]["omega"].get<double>(), own["omega"]["value"].get<double>());
  EXPECT_DOUBLE_EQ(check["mapcheck"]["wall_distance_mean_m"].get<double>(), own["wall_distance"]["mean"].get<double>());
  ASSERT_EQ(r["maps"].size(), 1u);
  const json& versions = r["maps"][0]["versions"];
  ASSERT_EQ(versions.size(), 2u);
  EXPECT_EQ(versions[1]["operation"], "edit");
  EXPECT_EQ(versions[1]["review"], "signed");
  EXPECT_TRUE(versions[1]["exported"].get<bool>());
  ASSERT_EQ(r["bundles"].size(), 1u);
  EXPECT_TRUE(r["bundles"][0]["demo_key"].get<bool>());
  EXPECT_TRUE(r["bundles"][0]["review_signed"].get<bool>());
  EXPECT_EQ(r["tasks"].size(), 6u);
  EXPECT_TRUE(r["warnings"].empty()) << r["warnings"];
}

TEST(Report, ThePageShowsEverySectionAndItsFiguresAndEscapesText) {
  RoomRun run;
  json r = buildReport(run.project, run.result.state_file);
  r["tasks"][0]["message"] = "<script>alert(1)</script>";
  const std::string html = renderReportHtml(r, {{"grid:none", "g.png", "a grid"}}, {"a note on figures"});
  for (const char* s : {"State of the maps", "Steps", "2D occupancy grids", "Review", "Vehicle bundles",
                        "Every task finished: 6 ran, 0 skipped", "demo key", "a note on figures", "checked by a test"})
    EXPECT_NE(html.find(s), std::string::npos) << s;
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;"), std::string::npos);
  EXPECT_EQ(html.find("g.png"), std::string::npos) << "a figure of no task is not placed";
  EXPECT_EQ(html.find("{{"), std::string::npos) << "every tag rendered";
}

TEST(Report, AStoppedPipelineSaysSoFirst) {
  test::TempDir dir;
  pipeline::Recipe recipe = pipeline::loadRecipe(test::writeRoomRecipe(dir));
  test::writeText(dir.file("truth2.pgm"), "P5\n3 3\n255\n");
  project::Project p = project::Project::create(dir.file("p"), "room");
  const pipeline::PipelineResult result = pipeline::runPipeline(p, recipe, {});
  const json r = buildReport(p, result.state_file);
  EXPECT_FALSE(r["ok"].get<bool>());
  const std::string html = renderReportHtml(r, {});
  EXPECT_NE(html.find("The pipeline stopped: 4 task(s) failed or were not reached"), std::string::npos);
  EXPECT_NE(html.find("truth2.pgm"), std::string::npos) << "the failure's message is in the steps table";
}

}  // namespace
}  // namespace adit::report
