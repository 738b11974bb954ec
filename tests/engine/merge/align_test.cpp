#include "engine/merge/align.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "engine/core/angles.hpp"
#include "tests/engine/merge/test_zone.hpp"
#include "tests/support/error_text.hpp"

using namespace adit;
using adit::test::errorOf;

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
      std::printf("err %.1f %.1f %.1f: dx %.4f dy %.4f dyaw %.4f deg rho %.4f overlap %.3f %.3f s [", e[0], e[1], e[2],
                  al.a_from_b.x - p.truth.x, al.a_from_b.y - p.truth.y,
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
      std::printf("err %.1f %.1f %.1f: refused: %s\n", e.x(), e.y(), e.z(), al.reason.c_str());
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
