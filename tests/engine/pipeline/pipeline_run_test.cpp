// A recipe runs into a project through the step registry: unchanged tasks are skipped, a
// failure stops it and the next run resumes there, --force runs a task again, a changed input
// runs what depends on it again.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/bundle/bundle.hpp"
#include "engine/bundle/keys.hpp"
#include "engine/pipeline/pipeline_run.hpp"
#include "engine/pipeline/recipe.hpp"
#include "tests/engine/pipeline/room_recipe.hpp"
#include "tests/support/temp_dir.hpp"

namespace adit::pipeline {
namespace {

std::vector<std::string> statuses(const PipelineResult& r) {
  std::vector<std::string> out;
  for (const TaskOutcome& t : r.tasks) out.push_back(toString(t.status));
  return out;
}

using Statuses = std::vector<std::string>;

TEST(Pipeline, ASecondRunSkipsEveryTaskAndReusesItsRuns) {
  test::TempDir dir;
  const Recipe recipe = loadRecipe(test::writeRoomRecipe(dir));
  project::Project p = project::Project::create(dir.file("p"), "room");
  const PipelineResult first = runPipeline(p, recipe, {});
  ASSERT_TRUE(first.ok()) << first.tasks[0].message;
  EXPECT_EQ(statuses(first), Statuses(6, "ran"));
  // The edited map's source is brought in as room@v0001, the edit makes v0002.
  EXPECT_EQ(first.tasks[1].output, "room@v0002");
  EXPECT_NE(first.tasks[3].message.find("signed by A. Tester (test)"), std::string::npos) << first.tasks[3].message;
  const std::size_t runs = p.runs().size();
  const PipelineResult second = runPipeline(p, recipe, {});
  EXPECT_EQ(statuses(second), Statuses(6, "skipped"));
  EXPECT_EQ(p.runs().size(), runs);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(second.tasks[i].run, first.tasks[i].run);
  EXPECT_EQ(p.map("room")->versions.size(), 2u);
  // The bundle is the project's, signed with the demo key made in the project.
  const std::string bundle = p.folder() + "/bundles/room-v0002.aditbundle";
  EXPECT_EQ(first.tasks[5].output, bundle);
  const bundle::BundleSummary s = bundle::verifyBundle(bundle, bundle::loadPublicKey(p.folder() + "/keys/demo.pub"));
  EXPECT_TRUE(s.demo_key);
  EXPECT_TRUE(s.review_signed);
  EXPECT_TRUE(std::filesystem::exists(pipelineStateFile(p, "room")));
}

TEST(Pipeline, AFailedTaskStopsTheRecipeAndTheNextRunResumesThere) {
  test::TempDir dir;
  const Recipe recipe = loadRecipe(test::writeRoomRecipe(dir));
  test::writeText(dir.file("truth2.pgm"), "P5\n3 3\n255\n");  // cut short
  project::Project p = project::Project::create(dir.file("p"), "room");
  const PipelineResult failed = runPipeline(p, recipe, {});
  EXPECT_FALSE(failed.ok());
  EXPECT_EQ(statuses(failed), (Statuses{"ran", "ran", "failed", "not reached", "not reached", "not reached"}));
  EXPECT_NE(failed.tasks[2].message.find("truth2.pgm"), std::string::npos) << failed.tasks[2].message;
  test::writeRoomMap(dir.file("truth2.yaml"));
  const PipelineResult resumed = runPipeline(p, recipe, {});
  EXPECT_TRUE(resumed.ok());
  EXPECT_EQ(statuses(resumed), (Statuses{"skipped", "skipped", "ran", "ran", "ran", "ran"}));
}

TEST(Pipeline, ForceRunsATaskAgainAndAChangedInputRunsWhatDependsOnIt) {
  test::TempDir dir;
  const Recipe recipe = loadRecipe(test::writeRoomRecipe(dir));
  project::Project p = project::Project::create(dir.file("p"), "room");
  ASSERT_TRUE(runPipeline(p, recipe, {}).ok());
  PipelineOptions force;
  force.force = {"check"};
  EXPECT_EQ(statuses(runPipeline(p, recipe, force)),
            (Statuses{"ran", "skipped", "skipped", "skipped", "skipped", "skipped"}));
  // Another edit: a new version of the room, checked, reviewed and bundled; the first
  // check's inputs did not change.
  test::writeText(dir.file("edits.json"),
                  R"({"edits": [{"op": "wall", "polyline": [[3.0, 2.0], [3.0, 4.0]], "width": 0.1}]})");
  const PipelineResult changed = runPipeline(p, recipe, {});
  EXPECT_EQ(statuses(changed), (Statuses{"skipped", "ran", "ran", "ran", "skipped", "ran"}));
  EXPECT_EQ(changed.tasks[1].output, "room@v0003");
  EXPECT_TRUE(std::filesystem::exists(p.folder() + "/bundles/room-v0003.aditbundle"));
  EXPECT_TRUE(std::filesystem::exists(p.folder() + "/bundles/room-v0002.aditbundle")) << "never overwritten";
}

TEST(Pipeline, AReferenceToATaskThatMadeNoMapFailsThatTaskWithTheReason) {
  test::TempDir dir;
  test::writeRoomRecipe(dir);
  test::writeText(dir.file("r.yaml"), R"(name: r
tasks:
  - id: check
    step: mapcheck
    inputs: {map: room.yaml, truth: truth.yaml}
  - id: review
    review: {map: $check}
)");
  project::Project p = project::Project::create(dir.file("p"), "r");
  const PipelineResult r = runPipeline(p, loadRecipe(dir.file("r.yaml")), {});
  EXPECT_EQ(statuses(r), (Statuses{"ran", "failed"}));
  EXPECT_NE(r.tasks[1].message.find("task 'check' made no map version"), std::string::npos) << r.tasks[1].message;
}

}  // namespace
}  // namespace adit::pipeline
