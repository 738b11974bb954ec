// Each kind of finding is found on a map made to have it, where it was put, and none on the
// clean map it was made from (a 10 m x 5 m roadway) nor on the simulator's true map.
#include "engine/review/findings.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "engine/io/grid_map_file.hpp"
#include "tests/support/sample_logs.hpp"

using namespace adit;
using review::Finding;

namespace {

constexpr double kRes = 0.05;

// Free roadway between two 0.1 m walls (rows 20-21 and 80-81 at 5 cm), unknown beyond them.
core::GridMap roadway() {
  core::GridMap m(200, 100, kRes, core::Pose2(0, 0, 0));
  for (int y = 20; y <= 81; ++y)
    for (int x = 0; x < 200; ++x) m.at(x, y) = (y <= 21 || y >= 80) ? 100 : 0;
  return m;
}

void fill(core::GridMap& m, int x0, int y0, int x1, int y1, std::int8_t v) {
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) m.at(x, y) = v;
}

std::vector<Finding> find(const core::GridMap& m) {
  review::ReviewInput in;
  in.map = &m;
  return review::findFindings(in);
}

std::vector<Finding> ofKind(const std::vector<Finding>& all, const std::string& kind) {
  std::vector<Finding> out;
  for (const Finding& f : all)
    if (f.kind == kind) out.push_back(f);
  return out;
}

bool contains(const Finding& f, double x, double y) {
  return x >= f.x_min && x <= f.x_max && y >= f.y_min && y <= f.y_max;
}

// The roadway's walls as points of a 3D map, at heights 0.2 to 2.5 m.
core::PointCloud wallsCloud(const core::GridMap& m) {
  core::PointCloud c;
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x)
      if (m.at(x, y) == 100)
        for (double z = 0.2; z <= 2.5; z += 0.1)
          c.points.emplace_back(static_cast<float>((x + 0.5) * kRes), static_cast<float>((y + 0.5) * kRes),
                                static_cast<float>(z));
  return c;
}

}  // namespace

TEST(Findings, TheCleanRoadwayHasNone) { EXPECT_TRUE(find(roadway()).empty()); }

TEST(Findings, AWallSeenTwiceIsABlockingDoubleWallWhereItIs) {
  core::GridMap m = roadway();
  fill(m, 60, 70, 139, 71, 100);  // a second wall 0.4 m inside the upper one, 4 m long
  const auto f = ofKind(find(m), "double_wall");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].severity, "blocking");
  EXPECT_TRUE(contains(f[0], 5.0, 3.8)) << f[0].x_min << " " << f[0].y_min << " " << f[0].x_max << " " << f[0].y_max;
  // The sliver's extent: the wall seen twice plus the closing's rounding at its ends.
  EXPECT_NEAR(f[0].evidence.at("length_m"), 4.5, 0.5);
  EXPECT_NEAR(f[0].evidence.at("gap_m"), 0.4, 0.1);
  EXPECT_GE(f[0].polygon.size(), 4u);
}

TEST(Findings, AnUnknownHoleInFreeSpaceBlocksOnlyWhenLarge) {
  core::GridMap m = roadway();
  fill(m, 40, 40, 59, 59, core::GridMap::kUnknown);    // 1 m^2
  fill(m, 120, 35, 159, 74, core::GridMap::kUnknown);  // 4 m^2
  auto f = ofKind(find(m), "unknown_hole");
  ASSERT_EQ(f.size(), 2u);
  std::sort(f.begin(), f.end(), [](const Finding& a, const Finding& b) { return a.x_min < b.x_min; });
  EXPECT_EQ(f[0].severity, "warning");
  EXPECT_NEAR(f[0].evidence.at("area_m2"), 1.0, 1e-9);
  EXPECT_EQ(f[1].severity, "blocking");
  EXPECT_TRUE(contains(f[1], 7.0, 2.7));
  // The unknown rock beyond the walls, which reaches the map's edge, is not a hole.
  EXPECT_TRUE(ofKind(find(roadway()), "unknown_hole").empty());
}

TEST(Findings, FreeSpaceBehindAThinWallIsSeeThrough) {
  core::GridMap m = roadway();
  fill(m, 100, 82, 119, 95, 0);  // beams that went through the upper wall
  const auto f = ofKind(find(m), "see_through");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_TRUE(contains(f[0], 5.5, 4.4));
  EXPECT_NEAR(f[0].evidence.at("area_m2"), 20 * 14 * kRes * kRes, 1e-9);
}

TEST(Findings, IsolatedSpeckleIsFoundAndNearbySpeckleIsOneFinding) {
  core::GridMap m = roadway();
  m.at(50, 50) = 100;
  m.at(55, 52) = 100;  // 0.3 m from the first: the same finding
  m.at(150, 45) = 100;
  fill(m, 100, 50, 104, 54, 100);  // 25 cells: an obstacle, not speckle
  auto f = ofKind(find(m), "speckle");
  ASSERT_EQ(f.size(), 2u);
  std::sort(f.begin(), f.end(), [](const Finding& a, const Finding& b) { return a.x_min < b.x_min; });
  EXPECT_EQ(f[0].evidence.at("cells"), 2);
  EXPECT_EQ(f[1].evidence.at("cells"), 1);
  EXPECT_TRUE(contains(f[1], 7.5, 2.27));
}

TEST(Findings, TheGridIsComparedWithThe3DMapsWallBandAtTheLidarsHeight) {
  const core::GridMap m = roadway();
  core::PointCloud cloud = wallsCloud(m);
  review::ReviewInput in;
  in.map = &m;
  in.cloud = &cloud;
  in.lidar_height = 1.0;
  EXPECT_TRUE(review::findFindings(in).empty());
  // Rock across the roadway that the grid says is free: a blocking mismatch.
  for (double y = 1.2; y < 3.9; y += 0.05)
    for (double z = 0.5; z < 1.5; z += 0.1)
      cloud.points.emplace_back(6.0f, static_cast<float>(y), static_cast<float>(z));
  auto f = ofKind(review::findFindings(in), "mismatch_3d");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].severity, "blocking");
  EXPECT_TRUE(contains(f[0], 6.0, 2.5));
  // Points above the band (a roof bolt at 2.4 m) say nothing about the LiDARs' plane.
  cloud = wallsCloud(m);
  for (double y = 1.2; y < 3.9; y += 0.05) cloud.points.emplace_back(3.0f, static_cast<float>(y), 2.4f);
  EXPECT_TRUE(ofKind(review::findFindings(in), "mismatch_3d").empty());
}

TEST(Findings, DisagreementWithThePreviousVersionCountsOnlyOutsideTheChange) {
  const core::GridMap previous = roadway();
  core::GridMap m = roadway();
  fill(m, 140, 22, 199, 79, 100);  // the far end is now rock: 3 m of the roadway changed
  review::ReviewInput in;
  in.map = &m;
  in.previous = &previous;
  auto f = ofKind(review::findFindings(in), "version_disagreement");
  ASSERT_FALSE(f.empty());
  for (const Finding& x : f) EXPECT_GE(x.x_max, 7.0);
  // The same change, inside the region the update said it changed: nothing to report.
  in.changed = {{{6.9, 0.9}, {10.0, 0.9}, {10.0, 4.1}, {6.9, 4.1}}};
  EXPECT_TRUE(ofKind(review::findFindings(in), "version_disagreement").empty());
}

TEST(Findings, TheSimulatorsTrueMapHasNoStructuralFinding) {
  const std::string run = test::sampleLog("rp_loop_60s");
  const core::GridMap truth = io::readGridMap(run + "/truth_map.yaml").map;
  const auto all = find(truth);
  for (const char* kind : {"double_wall", "see_through", "speckle"})
    EXPECT_TRUE(ofKind(all, kind).empty()) << kind << ": " << ofKind(all, kind).size();
}

TEST(Findings, FindingsAreNumberedInOrder) {
  core::GridMap m = roadway();
  m.at(50, 50) = 100;
  fill(m, 40, 60, 59, 69, core::GridMap::kUnknown);
  const auto f = find(m);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].id, "F001");
  EXPECT_EQ(f[0].kind, "unknown_hole");
  EXPECT_EQ(f[1].id, "F002");
  EXPECT_EQ(f[1].status, "open");
}
