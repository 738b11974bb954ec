#include "engine/eval/reference_source.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/error.hpp"
#include "tests/support/temp_dir.hpp"

using namespace adit;

TEST(ReferenceSource, AFileIsItsOwnReferenceWithoutMarkers) {
  const auto s = eval::resolveReference("/some/truth.tum");
  EXPECT_EQ(s.trajectory, "/some/truth.tum");
  EXPECT_EQ(s.markers, "");
}

TEST(ReferenceSource, ADroneRunFolderGivesItsGroundTruthAndItsManifestMarkers) {
  test::TempDir dir;
  test::writeText(dir.file("manifest.json"),
                  R"({"ground_truth": {"files": ["truth_base_link.tum"]},
                      "markers": [{"id": "M0", "distance_m": 0, "position": [0, 0, 0]}]})");
  test::writeText(dir.file("truth_base_link.tum"), "0 0 0 0 0 0 0 1\n");
  const auto s = eval::resolveReference(dir.path());
  EXPECT_EQ(s.trajectory, dir.file("truth_base_link.tum"));
  EXPECT_EQ(s.markers, dir.file("manifest.json"));
}

TEST(ReferenceSource, AnLhdRunFolderWithoutMarkersGivesTheFrontBodyTruth) {
  test::TempDir dir;
  test::writeText(dir.file("manifest.json"),
                  R"({"ground_truth": {"files": ["truth_front_body.tum", "truth_rear_body.tum"]}})");
  test::writeText(dir.file("truth_front_body.tum"), "0 0 0 0 0 0 0 1\n");
  const auto s = eval::resolveReference(dir.path());
  EXPECT_EQ(s.trajectory, dir.file("truth_front_body.tum"));
  EXPECT_EQ(s.markers, "");
}

TEST(ReferenceSource, AFolderWithoutManifestIsAnErrorNamingIt) {
  test::TempDir dir;
  try {
    eval::resolveReference(dir.path());
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.file(), dir.path());
    EXPECT_NE(std::string(e.what()).find("manifest.json"), std::string::npos);
  }
}

TEST(ReferenceSource, ASlamFolderGivesItsOptimisedTrajectoryElseItsOdometry) {
  test::TempDir dir;
  EXPECT_THROW(eval::resolveEstimate(dir.path()), core::Error);
  test::writeText(dir.file("odometry.tum"), "");
  EXPECT_EQ(eval::resolveEstimate(dir.path()), dir.file("odometry.tum"));
  test::writeText(dir.file("optimised.tum"), "");
  EXPECT_EQ(eval::resolveEstimate(dir.path()), dir.file("optimised.tum"));
  EXPECT_EQ(eval::resolveEstimate("/x/est.tum"), "/x/est.tum");
}
