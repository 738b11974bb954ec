#include "engine/merge/versions.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/atomic_file.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;
namespace fs = std::filesystem;

namespace {
core::GridMap mapWith(std::int8_t v) {
  core::GridMap m(8, 6, 0.05, core::Pose2(1, 2, 0), 0);
  m.at(3, 3) = v;
  return m;
}
}  // namespace

TEST(Versions, EveryMergeIsANewVersionAndNothingIsOverwritten) {
  test::TempDir dir;
  merge::VersionStore store(dir.path());
  EXPECT_FALSE(store.current());
  const auto v1 = store.add("base", "", mapWith(0), R"({"input": "a.yaml"})");
  const std::string v1Yaml = core::readFile(v1.folder + "/map.yaml");
  const std::string v1Pgm = core::readFile(v1.folder + "/map.pgm");
  const auto v2 = store.add("merge", v1.id, mapWith(100), R"({"transform": {"x": 1}})",
                            [](const std::string& f, const merge::VersionInfo& v) {
                              core::writeFileAtomic(f + "/diff.json", "{\"version\": \"" + v.id + "\"}");
                            });
  store.publish();
  EXPECT_EQ(v1.id, "v0001");
  EXPECT_EQ(v2.id, "v0002");
  EXPECT_EQ(v2.parent, "v0001");
  EXPECT_EQ(core::readFile(v1.folder + "/map.yaml"), v1Yaml);  // untouched
  EXPECT_EQ(core::readFile(v1.folder + "/map.pgm"), v1Pgm);
  EXPECT_EQ(core::readFile(v2.folder + "/diff.json"), "{\"version\": \"v0002\"}");
  EXPECT_EQ(store.current()->id, "v0002");
  EXPECT_EQ(store.loadMap(*store.current()).at(3, 3), 100);
  EXPECT_TRUE(fs::exists(dir.file("map.yaml")));
  EXPECT_NE(core::readFile(dir.file("versions.json")).find("\"current\": \"v0002\""), std::string::npos);
  // No temporary folder is left behind.
  for (const auto& e : fs::directory_iterator(dir.file("versions")))
    EXPECT_EQ(e.path().filename().string().rfind(".tmp", 0), std::string::npos);
}

TEST(Versions, AnyVersionCanBeRestoredAsANewVersion) {
  test::TempDir dir;
  merge::VersionStore store(dir.path());
  const auto v1 = store.add("base", "", mapWith(0), "{}");
  store.add("merge", v1.id, mapWith(100), "{}");
  const core::GridMap old = store.loadMap(store.find("v0001"));
  const auto v3 = store.add("restore", "v0002", old, R"({"restored_from": "v0001"})");
  store.publish();
  EXPECT_EQ(v3.id, "v0003");
  EXPECT_EQ(v3.map_hash, v1.map_hash);
  EXPECT_EQ(store.list().size(), 3u);
  EXPECT_EQ(merge::mapHash(store.loadMap(*store.current())), v1.map_hash);
  EXPECT_EQ(store.loadMap(store.find("v0002")).at(3, 3), 100);  // still there
}

TEST(Versions, ARemapStartsANewChain) {
  test::TempDir dir;
  merge::VersionStore store(dir.path());
  const auto v1 = store.add("base", "", mapWith(0), "{}");
  store.add("merge", v1.id, mapWith(100), "{}");
  const auto v3 = store.add("remap", "", mapWith(0), R"({"replaces": "v0002"})");
  EXPECT_EQ(v3.parent, "");
  EXPECT_EQ(store.current()->kind, "remap");
}

TEST(Versions, AMissingVersionAndABrokenVersionFileAreErrorsNamingThem) {
  test::TempDir dir;
  merge::VersionStore store(dir.path());
  store.add("base", "", mapWith(0), "{}");
  std::string e = test::errorOf([&] { store.find("v0009"); });
  EXPECT_NE(e.find("v0009"), std::string::npos) << e;
  EXPECT_NE(e.find("v0001"), std::string::npos) << e;  // says which exist
  test::writeText(dir.file("versions/v0001/version.json"), "{ not json");
  e = test::errorOf([&] { store.list(); });
  EXPECT_NE(e.find("v0001/version.json"), std::string::npos) << e;
}

TEST(Versions, HashesAreEqualForEqualMapsOnly) {
  EXPECT_EQ(merge::mapHash(mapWith(0)), merge::mapHash(mapWith(0)));
  EXPECT_NE(merge::mapHash(mapWith(0)), merge::mapHash(mapWith(100)));
  core::GridMap moved = mapWith(0);
  moved.origin.x += 0.05;
  EXPECT_NE(merge::mapHash(mapWith(0)), merge::mapHash(moved));
}
