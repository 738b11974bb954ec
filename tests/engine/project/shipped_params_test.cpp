// Every parameter file shipped in resources/params/ loads into its step's parameters (the
// file name's first word names the step), so a renamed or misspelt key fails here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/params.hpp"
#include "engine/project/step_registry.hpp"

namespace fs = std::filesystem;

TEST(ShippedParams, EveryFileLoadsIntoItsStepsParameters) {
  int files = 0;
  for (const auto& e : fs::directory_iterator(std::string(ADIT_SOURCE_DIR) + "/resources/params")) {
    if (e.path().extension() != ".yaml") continue;
    const std::string name = e.path().stem().string();
    const adit::project::Step* step = adit::project::findStep(name.substr(0, name.find('_')));
    ASSERT_NE(step, nullptr) << name << ": its first word names no step";
    auto params = step->makeParams();
    std::ifstream f(e.path());
    std::stringstream text;
    text << f.rdbuf();
    EXPECT_NO_THROW(params->loadYaml(text.str(), e.path().string())) << name;
    ++files;
  }
  EXPECT_GE(files, 2);
}
