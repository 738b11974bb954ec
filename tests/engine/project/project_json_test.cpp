// project.json that nlohmann refuses in any way: Project::open names the file, never lets one of
// nlohmann's exceptions escape (the class of failure adit_fuzz_review found in the review reader).
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/project/project.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;

TEST(ProjectJson, ANumberNoDoubleHoldsIsRefusedNamingTheFile) {
  test::TempDir dir;
  const std::string folder = dir.file("site.adit");
  std::filesystem::create_directories(folder);
  test::writeText(folder + "/project.json", R"({"format": "adit-project", "format_version": 1e999})");
  EXPECT_EQ(test::errorOf([&] { project::Project::open(folder, project::Project::Access::ReadOnly); }),
            folder + "/project.json: not valid JSON (number overflow parsing '1e999')");
}
