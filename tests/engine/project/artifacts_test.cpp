#include "engine/project/artifacts.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/temp_dir.hpp"

using namespace adit;
using project::ArtifactKind;
using project::artifactKindOf;
namespace fs = std::filesystem;

TEST(Artifacts, FilesAreClassifiedByExtensionWhateverTheCase) {
  EXPECT_EQ(artifactKindOf("/x/log.bag"), ArtifactKind::Log);
  EXPECT_EQ(artifactKindOf("/x/MAP.PCD"), ArtifactKind::Cloud);
  EXPECT_EQ(artifactKindOf("/x/map.ply"), ArtifactKind::Cloud);
  EXPECT_EQ(artifactKindOf("/x/odom.tum"), ArtifactKind::Trajectory);
  EXPECT_EQ(artifactKindOf("/x/poses.kitti"), ArtifactKind::Trajectory);
  EXPECT_EQ(artifactKindOf("/x/manifest.json"), ArtifactKind::Manifest);
  EXPECT_EQ(artifactKindOf("/x/project.json"), ArtifactKind::Project);
  EXPECT_EQ(artifactKindOf("/x/notes.txt"), ArtifactKind::Other);
}

TEST(Artifacts, YamlIsAMapWithAnImageKeyAndAScenarioWithNameAndWorld) {
  test::TempDir dir;
  test::writeText(dir.file("map.yaml"), "image: map.pgm\nresolution: 0.05\n");
  test::writeText(dir.file("scenario.yaml"), "name: s\nworld:\n  type: room_and_pillar\n");
  test::writeText(dir.file("params.yaml"), "resolution: 0.05\n");
  test::writeText(dir.file("broken.yaml"), "image: [unclosed\n");
  EXPECT_EQ(artifactKindOf(dir.file("map.yaml")), ArtifactKind::GridMap);
  EXPECT_EQ(artifactKindOf(dir.file("scenario.yaml")), ArtifactKind::Scenario);
  EXPECT_EQ(artifactKindOf(dir.file("params.yaml")), ArtifactKind::Other);
  // Broken YAML opens as a map, so that the map reader reports the syntax error and line.
  EXPECT_EQ(artifactKindOf(dir.file("broken.yaml")), ArtifactKind::GridMap);
}

TEST(Artifacts, FoldersAreProjectsOrRunOutputsByTheirFiles) {
  test::TempDir dir;
  fs::create_directories(dir.file("p"));
  fs::create_directories(dir.file("r"));
  test::writeText(dir.file("p/project.json"), "{}");
  test::writeText(dir.file("r/manifest.json"), "{}");
  EXPECT_EQ(artifactKindOf(dir.file("p")), ArtifactKind::Project);
  EXPECT_EQ(artifactKindOf(dir.file("r")), ArtifactKind::RunFolder);
  EXPECT_EQ(artifactKindOf(dir.path()), ArtifactKind::Other);
}

TEST(Artifacts, ListingLeavesOutMapImagesLocksAndTemporaries) {
  test::TempDir dir;
  for (const char* f : {"b.pgm", "b.yaml", "lonely.png", "x.lock", ".hidden", "a.bag", "c.pcd.tmp123"})
    test::writeText(dir.file(f), "image: b.pgm\n");
  std::vector<std::string> names;
  for (const auto& a : project::listArtifacts(dir.path())) names.push_back(fs::path(a.path).filename().string());
  EXPECT_EQ(names, (std::vector<std::string>{"a.bag", "b.yaml", "lonely.png"}));
  EXPECT_TRUE(project::listArtifacts(dir.file("missing")).empty());
}

TEST(Artifacts, AFoldersContentLeavesOutTheIndexCachesAditWritesNextToWhatItRead) {
  test::TempDir dir;
  fs::create_directories(dir.file("sample"));
  test::writeText(dir.file("sample/world_survey.pcd"), "cloud");
  test::writeText(dir.file("sample/log.bag"), "bag");
  const auto before = project::artifactFiles(dir.file("sample"));
  // The correction step reading the survey writes its index beside it: the folder is unchanged.
  test::writeText(dir.file("sample/world_survey.pcd.adit-index"), "index");
  EXPECT_EQ(project::artifactFiles(dir.file("sample")), before);
  EXPECT_EQ(before.size(), 2u);
}
