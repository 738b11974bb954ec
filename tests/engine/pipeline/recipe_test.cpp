// Recipes are checked whole before anything runs: every mistake names the file, the line and
// the problem.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/error.hpp"
#include "engine/pipeline/recipe.hpp"
#include "tests/engine/pipeline/room_recipe.hpp"
#include "tests/support/temp_dir.hpp"

namespace adit::pipeline {
namespace {

std::string errorOf(const std::string& recipeText) {
  test::TempDir dir;
  test::writeRoomRecipe(dir);
  test::writeText(dir.file("bad.yaml"), recipeText);
  try {
    loadRecipe(dir.file("bad.yaml"));
  } catch (const core::Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Recipe, TheRoomRecipeReadsWithItsTasksReferencesAndParameters) {
  test::TempDir dir;
  const Recipe r = loadRecipe(test::writeRoomRecipe(dir));
  EXPECT_EQ(r.name, "room");
  ASSERT_EQ(r.tasks.size(), 6u);
  EXPECT_EQ(r.tasks[1].map_id, "room");
  EXPECT_EQ(r.tasks[2].inputs[0], (std::pair<std::string, std::string>{"map", "$edited/map.yaml"}));
  EXPECT_NE(r.tasks[2].params_yaml.find("tolerance: 2"), std::string::npos) << r.tasks[2].params_yaml;
  EXPECT_EQ(r.tasks[3].kind, RecipeTask::Kind::Review);
  EXPECT_TRUE(r.tasks[3].sign);
  EXPECT_EQ(r.tasks[5].kind, RecipeTask::Kind::Bundle);
  EXPECT_TRUE(r.tasks[5].demo_key);
  EXPECT_EQ(taskWhat(r.tasks[4]), "zones");
  EXPECT_EQ(splitReference("$edited/map.yaml"), (std::pair<std::string, std::string>{"edited", "map.yaml"}));
  EXPECT_EQ(splitReference("a/b"), (std::pair<std::string, std::string>{"", ""}));
}

TEST(Recipe, EveryShippedRecipeReads) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(ADIT_SOURCE_DIR) + "/sample_logs/recipes")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(loadRecipe(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 3);
}

TEST(Recipe, MistakesAreNamedWithTheirLine) {
  EXPECT_NE(errorOf("name: x\ntasks:\n  - id: a\n    step: mapcheck\n    inputs: {map: room.yaml, truth: truth.yaml}\n"
                    "speed: 3\n")
                .find("line 6: unknown key 'speed'"),
            std::string::npos);
  EXPECT_NE(errorOf("name: x\ntasks:\n  - id: a\n    step: mapcheck\n    inputs: {map: room.yaml, truth: truth.yaml, "
                    "colour: red}\n")
                .find("line 5: 'tasks.a.inputs.colour': mapcheck has no input 'colour'"),
            std::string::npos);
  EXPECT_NE(
      errorOf("name: x\ntasks:\n  - id: a\n    step: mapcheck\n    inputs: {map: $b/map.yaml, truth: truth.yaml}\n"
              "  - id: b\n    step: edit\n    inputs: {map: room.yaml, edits: edits.json}\n")
          .find("'$b' is neither a log of the recipe nor an earlier task"),
      std::string::npos);
  EXPECT_NE(errorOf("name: x\ntasks:\n  - id: a\n    step: teleport\n")
                .find("line 4: 'tasks.a.step': unknown step 'teleport'"),
            std::string::npos);
  EXPECT_NE(
      errorOf("name: x\ntasks:\n  - id: a\n    step: mapcheck\n    inputs: {map: nowhere.yaml, truth: truth.yaml}\n")
          .find("(no error)"),
      std::string::npos)
      << "a missing input file is the step's to report, when it runs";
  EXPECT_NE(
      errorOf("name: x\nlogs:\n  l: {bag: nowhere.bag}\ntasks:\n  - id: a\n    step: slam\n    inputs: {log: $l}\n")
          .find("nowhere.bag does not exist"),
      std::string::npos);
  EXPECT_NE(errorOf("name: x\ntasks:\n  - id: a\n    step: merge\n    inputs: {update: room.yaml}\n")
                .find("'tasks.a.inputs.base' is missing"),
            std::string::npos);
  EXPECT_NE(errorOf("name: x\ntasks:\n  - id: a\n    step: mapcheck\n    inputs: {map: room.yaml, truth: truth.yaml}\n"
                    "  - id: a\n    zones: {map: room, file: zones.json}\n")
                .find("line 6: task id 'a' is used twice"),
            std::string::npos);
}

// A list or a mapping as a key ('? [a, b]') escaped yaml-cpp's conversion as an internal
// error (exit 3) from `adit pipeline`.
TEST(Recipe, AKeyThatIsNotANameIsRefusedWithItsLine) {
  EXPECT_NE(errorOf("name: x\nlogs:\n  ? [a, b]\n  : {scenario: y.yaml}\ntasks: []\n")
                .find("line 3: a key in 'logs' is not a name"),
            std::string::npos);
  EXPECT_NE(errorOf("name: x\n? {a: 1}\n: 2\ntasks: []\n").find("line 2: a key in 'the recipe' is not a name"),
            std::string::npos);
  EXPECT_NE(errorOf("name: x\ntasks:\n  - id: a\n    step: mapcheck\n    inputs:\n      ? [map]\n      : room.yaml\n")
                .find("line 6: a key in 'tasks.a.inputs' is not a name"),
            std::string::npos);
}

TEST(Recipe, AParameterTypoNamesTheRecipesLine) {
  const std::string e = errorOf(
      "name: x\ntasks:\n  - id: a\n    step: mapcheck\n    inputs: {map: room.yaml, truth: truth.yaml}\n"
      "    params:\n      tolerance: 2\n      tolerence_cells: 3\n");
  EXPECT_NE(e.find("bad.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("line 8"), std::string::npos) << e;
  EXPECT_NE(e.find("tolerence_cells"), std::string::npos) << e;
}

}  // namespace
}  // namespace adit::pipeline
