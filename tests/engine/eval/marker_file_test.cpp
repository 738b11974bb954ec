#include "engine/eval/marker_file.hpp"

#include <gtest/gtest.h>

#include "engine/core/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;

namespace {

std::string errorOf(const std::string& path) {
  try {
    eval::readMarkers(path);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MarkerFile, ReadsTheMarkersOfASimulationManifest) {
  test::TempDir dir;
  test::writeText(dir.file("manifest.json"),
                  R"({"format": "adit-simulation-manifest/1", "markers": [
                       {"id": "M0", "distance_m": 0, "position": [0, 0, 0]},
                       {"id": "M100", "distance_m": 100, "position": [99.8, 3.1, 1.2]}]})");
  const auto m = eval::readMarkers(dir.file("manifest.json"));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[1].id, "M100");
  EXPECT_EQ(m[1].distance_m, 100);
  EXPECT_EQ(m[1].position, Eigen::Vector3d(99.8, 3.1, 1.2));
}

TEST(MarkerFile, ReadsACsvWithAHeaderAndComments) {
  test::TempDir dir;
  test::writeText(dir.file("markers.csv"),
                  "# surveyed 2024-05\nid,distance_m,x,y,z\nM0, 0, 0, 0, 0\nM100,100,100,0.5,-1\n");
  const auto m = eval::readMarkers(dir.file("markers.csv"));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].id, "M0");
  EXPECT_EQ(m[1].position, Eigen::Vector3d(100, 0.5, -1));
}

TEST(MarkerFile, AManifestWithoutMarkersIsAnErrorNamingTheFile) {
  test::TempDir dir;
  test::writeText(dir.file("manifest.json"), R"({"format": "adit-simulation-manifest/1", "world": {}})");
  const std::string msg = errorOf(dir.file("manifest.json"));
  EXPECT_NE(msg.find(dir.file("manifest.json")), std::string::npos) << msg;
  EXPECT_NE(msg.find("has no markers"), std::string::npos) << msg;
  test::writeText(dir.file("empty.csv"), "id,distance_m,x,y,z\n");
  EXPECT_NE(errorOf(dir.file("empty.csv")).find("has no markers"), std::string::npos);
}

TEST(MarkerFile, BadRecordsAreErrorsNamingTheRecord) {
  test::TempDir dir;
  test::writeText(dir.file("m.csv"), "M0,0,0,0,0\nM100,100,abc,0,0\n");
  EXPECT_NE(errorOf(dir.file("m.csv")).find("line 2"), std::string::npos) << errorOf(dir.file("m.csv"));
  test::writeText(dir.file("short.csv"), "M0,0,0,0\n");
  EXPECT_NE(errorOf(dir.file("short.csv")).find("4 columns"), std::string::npos);
  test::writeText(dir.file("twice.csv"), "M0,0,0,0,0\nM0,1,1,0,0\n");
  EXPECT_NE(errorOf(dir.file("twice.csv")).find("appears twice"), std::string::npos);
  test::writeText(dir.file("bad.json"), R"({"markers": [{"id": "M0", "distance_m": 0, "position": [0, 0]}]})");
  EXPECT_NE(errorOf(dir.file("bad.json")).find("markers[0]"), std::string::npos) << errorOf(dir.file("bad.json"));
  test::writeText(dir.file("broken.json"), "{\"markers\": [");
  EXPECT_NE(errorOf(dir.file("broken.json")).find("not valid JSON"), std::string::npos);
  EXPECT_NE(errorOf(dir.file("missing.csv")).find("missing.csv"), std::string::npos);
}
