#include "engine/merge/regrid.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/error_text.hpp"

using namespace adit;

namespace {
const merge::CellClassifier kCls{merge::CellParams{}};
}

TEST(Regrid, TheCommonFrameIsAsCellGridGrownToCoverB) {
  const core::GridMap a(100, 80, 0.05, core::Pose2(-1, -2, 0));
  const core::GridMap b(40, 40, 0.1, core::Pose2(0, 0, 0));
  // B (4 m x 4 m) placed 4 m east and 1 m north sticks out of A (-1..4, -2..2 m) east and north.
  const merge::Frame f = merge::unionFrame(a, b, core::Pose2(4, 1, 0));
  EXPECT_DOUBLE_EQ(f.resolution, 0.05);
  EXPECT_NEAR(f.x0, -1, 1e-9);
  EXPECT_NEAR(f.y0, -2, 1e-9);
  EXPECT_EQ(f.width, 180);   // -1 .. 8 m
  EXPECT_EQ(f.height, 140);  // -2 .. 5 m
  // A lands on it unchanged.
  core::GridMap a2 = a;
  a2.at(3, 4) = 100;
  const core::GridMap on = merge::placeOnFrame(a2, f);
  EXPECT_EQ(on.at(3, 4), 100);
}

TEST(Regrid, ACoarserUpdateIsSampledAtCellCentresWithoutNote) {
  core::GridMap b(10, 10, 0.1, core::Pose2(0, 0, 0), 0);
  b.at(4, 4) = 100;
  merge::Frame f{0.05, 0, 0, 20, 20};
  const core::GridMap r = merge::resample(b, core::Pose2(), f, kCls);
  for (int y = 8; y < 10; ++y)
    for (int x = 8; x < 10; ++x) EXPECT_EQ(r.at(x, y), 100);
  EXPECT_EQ(r.at(7, 8), 0);
  EXPECT_EQ(merge::resolutionNote(0.05, 0.1), "");
}

TEST(Regrid, AFinerUpdateLosesNoWall) {
  core::GridMap b(40, 40, 0.025, core::Pose2(0, 0, 0), 0);
  for (int x = 0; x < 40; ++x) b.at(x, 13) = 100;  // a one-cell (2.5 cm) wall
  merge::Frame f{0.05, 0, 0, 20, 20};
  const core::GridMap r = merge::resample(b, core::Pose2(), f, kCls);
  for (int x = 0; x < 20; ++x) EXPECT_EQ(r.at(x, 6), 100) << x;
}

TEST(Regrid, ResolutionsThatDoNotDivideAreRegriddedAndSaySo) {
  const std::string note = merge::resolutionNote(0.05, 0.07);
  EXPECT_NE(note.find("do not divide"), std::string::npos) << note;
  EXPECT_NE(note.find("re-gridded"), std::string::npos) << note;
  core::GridMap b(30, 30, 0.07, core::Pose2(0, 0, 0), 0);
  for (int y = 0; y < 30; ++y) b.at(15, y) = 100;  // wall at x = 1.05 .. 1.12 m
  merge::Frame f{0.05, 0, 0, 42, 42};
  const core::GridMap r = merge::resample(b, core::Pose2(), f, kCls);
  int walls = 0;
  for (int x = 0; x < 42; ++x) walls += r.at(x, 20) == 100 ? 1 : 0;
  EXPECT_GE(walls, 1);
  EXPECT_LE(walls, 3);
  EXPECT_EQ(r.at(21, 20), 100);  // x = 1.05 .. 1.10 m, centre 1.075 m in B cell 15
}

TEST(Regrid, ARotatedOriginOfTheBaseIsAnError) {
  const core::GridMap a(10, 10, 0.05, core::Pose2(0, 0, 0.3)), b(10, 10, 0.05, core::Pose2());
  const std::string e = test::errorOf([&] { merge::unionFrame(a, b, core::Pose2(), "A.yaml"); });
  EXPECT_NE(e.find("A.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("origin"), std::string::npos) << e;
}
