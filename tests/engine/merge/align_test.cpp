#include "engine/merge/align.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "engine/core/angles.hpp"
#include "tests/engine/merge/map_windows.hpp"
#include "tests/engine/merge/paint.hpp"
#include "tests/engine/merge/test_zone.hpp"
#include "tests/support/error_text.hpp"

using namespace adit;
using adit::test::errorOf;
using adit::test::thickWalls;
using adit::test::windowOf;

namespace {

// The update drive of blast 1 (heading N2): starts 12 m before the new face, heading into it.
struct Pair {
  const core::GridMap& a = test::zoneTruth(0);
  core::GridMap b;
  core::Pose2 truth;  // A_from_B
  Pair() {
    Eigen::Vector2d face, dir;
    test::blastFace(1, face, dir);
    const Eigen::Vector2d s = face - 14 * dir;
    truth = core::Pose2(s.x(), s.y(), std::atan2(dir.y(), dir.x()));
    b = test::updateMap(test::zoneTruth(1), face - 4 * dir, truth);
  }
};

const Pair& pair() {
  static const Pair p;
  return p;
}

double angleDiffDeg(double a, double b) {
  return std::abs(std::atan2(std::sin(a - b), std::cos(a - b))) / core::kRadPerDeg;
}

}  // namespace

// The paper's targets: from a localization up to 1 m and 5 degrees off, the transform comes
// back within one cell (5 cm) and 0.2 degrees.
TEST(Align, RecoversTheTransformFromOneMetreAndFiveDegreesOff) {
  const Pair& p = pair();
  const merge::CellClassifier cls{merge::CellParams{}};
  const double errors[][3] = {{1, 0, 5},     {-1, 0, -5},     {0, 1, -5}, {0, -1, 5},
                              {0.7, 0.7, 5}, {-0.7, 0.7, -3}, {0, 0, 0}};
  for (const auto& e : errors) {
    const core::Pose2 guess =
        p.truth * core::Pose2(e[0], e[1], e[2] * core::kRadPerDeg);  // error in the drive's start frame
    const merge::Alignment al = merge::alignMaps(p.a, p.b, guess, merge::AlignParams{}, cls);
    EXPECT_FALSE(al.refused) << al.reason;
    EXPECT_LT(std::hypot(al.a_from_b.x - p.truth.x, al.a_from_b.y - p.truth.y), 0.05)
        << e[0] << "," << e[1] << "," << e[2] << " -> " << al.a_from_b.x << "," << al.a_from_b.y;
    EXPECT_LT(angleDiffDeg(al.a_from_b.yaw, p.truth.yaw), 0.2) << e[0] << "," << e[1] << "," << e[2];
    EXPECT_GT(al.correlation, 0.6);
    if (std::getenv("ADIT_MERGE_VERBOSE")) {  // the figures of the merge note
      std::printf(
          "err %.1f %.1f %.1f: cond %.3f walls %.3f / %.3f dx %.4f dy %.4f dyaw %.4f deg rho %.4f overlap %.3f %.3f s "
          "[",
          e[0], e[1], e[2], al.conditioning, al.walls_b_on_a, al.walls_a_on_b, al.a_from_b.x - p.truth.x,
          al.a_from_b.y - p.truth.y,
          std::atan2(std::sin(al.a_from_b.yaw - p.truth.yaw), std::cos(al.a_from_b.yaw - p.truth.yaw)) /
              core::kRadPerDeg,
          al.correlation, al.overlap, al.seconds);
      for (const auto& l : al.levels) std::printf(" %.2f:%.4f/%.3fs", l.cell, l.correlation, l.seconds);
      std::printf(" ]\n");
    }
  }
}

TEST(Align, RefusesATenMetreErrorInsteadOfMergingALookAlike) {
  const Pair& p = pair();
  const merge::CellClassifier cls{merge::CellParams{}};
  for (const auto& e : {Eigen::Vector3d(10, 0, 0), Eigen::Vector3d(0, 10, 0), Eigen::Vector3d(-7, 7, 5)}) {
    const core::Pose2 guess = p.truth * core::Pose2(e.x(), e.y(), e.z() * core::kRadPerDeg);
    const merge::Alignment al = merge::alignMaps(p.a, p.b, guess, merge::AlignParams{}, cls);
    EXPECT_TRUE(al.refused) << e.transpose() << ": got " << al.a_from_b.x - p.truth.x << ","
                            << al.a_from_b.y - p.truth.y << " correlation " << al.correlation << " shift " << al.shift
                            << " overlap " << al.overlap;
    if (std::getenv("ADIT_MERGE_VERBOSE"))
      std::printf("err %.1f %.1f %.1f: refused: %s (walls %.3f / %.3f)\n", e.x(), e.y(), e.z(), al.reason.c_str(),
                  al.walls_b_on_a, al.walls_a_on_b);
    EXPECT_FALSE(al.reason.empty());
  }
}

TEST(Align, AnUpdateWithoutWallsIsAnErrorNamingIt) {
  const Pair& p = pair();
  core::GridMap b = p.b;
  for (auto& v : b.cells)
    if (v == 100) v = 0;
  const std::string e = errorOf([&] {
    merge::alignMaps(p.a, b, p.truth, merge::AlignParams{}, merge::CellClassifier{merge::CellParams{}}, "A.yaml",
                     "B.yaml");
  });
  EXPECT_NE(e.find("B.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("0 occupied cells"), std::string::npos) << e;
}

TEST(Align, AnUpdatePlacedEntirelyOutsideTheBaseIsAnError) {
  const Pair& p = pair();
  const std::string e = errorOf([&] {
    merge::alignMaps(p.a, p.b, core::Pose2(500, 500, 0), merge::AlignParams{},
                     merge::CellClassifier{merge::CellParams{}}, "A.yaml", "B.yaml");
  });
  EXPECT_NE(e.find("A.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("entirely outside"), std::string::npos) << e;
}

// Issue 21's refused merge, as far as it could be rebuilt here: a 22 m window of a clean map with
// one-cell walls (a corner: two walls and a pillar), turned 2 degrees and moved 0.5 m, merged into
// a map whose walls are three cells thick. It is accepted, within 5 cm, from no guess and from the
// truth, also when the window's rock is painted solid (as drawn maps often have it): the merge
// compares wall faces, not wall thickness or how rock is painted.
TEST(Align, AcceptsAOneCellWalledCornerWindowTurnedTwoDegreesFromTheGuessOrTheTruth) {
  const core::GridMap& thin = test::zoneTruth(0);
  const core::GridMap a = thickWalls(thin, 2);
  const merge::CellClassifier cls{merge::CellParams{}};
  const core::Pose2 truth(0.4, 0.3, 2 * core::kRadPerDeg);
  for (const bool paintRock : {false, true}) {
    const core::GridMap b = windowOf(thin, a.origin.x - 1, a.origin.y - 1, 22, truth, paintRock);
    for (const core::Pose2& guess : {core::Pose2(0, 0, 0), truth}) {
      const merge::Alignment al = merge::alignMaps(a, b, guess, merge::AlignParams{}, cls);
      if (std::getenv("ADIT_MERGE_VERBOSE"))
        std::printf("guess %.2f %.2f %.2f: refused %d (%s) rho %.3f overlap %.3f err %.4f %.4f %.4f deg\n", guess.x,
                    guess.y, guess.yaw, al.refused, al.reason.c_str(), al.correlation, al.overlap,
                    al.a_from_b.x - truth.x, al.a_from_b.y - truth.y, angleDiffDeg(al.a_from_b.yaw, truth.yaw));
      EXPECT_FALSE(al.refused) << al.reason;
      EXPECT_LT(std::hypot(al.a_from_b.x - truth.x, al.a_from_b.y - truth.y), 0.05) << "rock painted " << paintRock;
      EXPECT_LT(angleDiffDeg(al.a_from_b.yaw, truth.yaw), 0.2);
    }
  }
}

// The correlation of blurred walls is not the judge on its own: held to a correlation no map
// reaches, a right alignment is still accepted because its walls lie on A's both ways, and a
// look-alike 10 m off is still refused, saying how few walls agree.
TEST(Align, WallsAgreeingBothWaysAcceptALowCorrelationAndALookAlikeStaysRefused) {
  const Pair& p = pair();
  const merge::CellClassifier cls{merge::CellParams{}};
  merge::AlignParams strict;
  strict.min_correlation = 0.99;
  const merge::Alignment right = merge::alignMaps(p.a, p.b, p.truth * core::Pose2(0.5, 0, 0), strict, cls);
  EXPECT_FALSE(right.refused) << right.reason;
  EXPECT_LT(right.correlation, 0.99);
  EXPECT_GT(std::min(right.walls_b_on_a, right.walls_a_on_b), strict.min_wall_agreement);
  const merge::Alignment wrong = merge::alignMaps(p.a, p.b, p.truth * core::Pose2(0, 10, 0), strict, cls);
  ASSERT_TRUE(wrong.refused);
  EXPECT_LT(std::min(wrong.walls_b_on_a, wrong.walls_a_on_b), strict.min_wall_agreement);
  EXPECT_NE(wrong.reason.find("of B's walls lie within"), std::string::npos) << wrong.reason;
}

// A window of a straight stretch (two parallel walls) pins nothing along it: refused as such,
// with the direction, instead of merged wherever the guess put it.
TEST(Align, AStraightStretchIsRefusedAsNotPinnedAlongIt) {
  const core::GridMap a = test::paintRooms({{0, 4, 60, 9}}, 60, 13);  // a 5 m wide roadway along x
  const merge::CellClassifier cls{merge::CellParams{}};
  const core::Pose2 truth(0.3, 0.1, 1 * core::kRadPerDeg);
  const core::GridMap b = windowOf(a, 20, 2, 9, truth, false);
  const merge::Alignment al = merge::alignMaps(a, b, core::Pose2(0, 0, 0), merge::AlignParams{}, cls);
  ASSERT_TRUE(al.refused);
  EXPECT_NE(al.reason.find("straight stretch"), std::string::npos) << al.reason;
  EXPECT_LT(std::abs(std::remainder(al.weak_direction_deg, 180.0)), 10) << al.weak_direction_deg;  // along x
  // The corner window of the zone is well pinned.
  const core::GridMap& zone = test::zoneTruth(0);
  const merge::Alignment corner = merge::alignMaps(
      zone, windowOf(zone, zone.origin.x - 1, zone.origin.y - 1, 22, truth, false), truth, merge::AlignParams{}, cls);
  EXPECT_FALSE(corner.refused) << corner.reason;
  EXPECT_GT(corner.conditioning, 0.2);
}
