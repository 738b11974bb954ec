#include "engine/eval/alignment.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.hpp"

using namespace adit;
using eval::Similarity;

namespace {

/// A non-degenerate 3D point set: a climbing helix.
Eigen::Matrix3Xd helix(int n) {
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i) p.col(i) = Eigen::Vector3d(10 * std::cos(0.2 * i), 10 * std::sin(0.2 * i), 0.3 * i);
  return p;
}

Eigen::Matrix3d rotZ(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

}  // namespace

TEST(Umeyama, Se3RecoversARotationOf90DegreesAboutZAndAShift) {
  // ref = R * est + t with R = 90 deg about z, t = (5, -2, 1): est = R^T (ref - t).
  const Eigen::Matrix3Xd ref = helix(40);
  const Eigen::Matrix3d R = rotZ(M_PI / 2);
  const Eigen::Vector3d t(5, -2, 1);
  const Eigen::Matrix3Xd est = R.transpose() * (ref.colwise() - t);
  const auto s = eval::umeyama(est, ref, false);
  ASSERT_TRUE(s);
  EXPECT_LT((s->rotation - R).norm(), 1e-9);
  EXPECT_LT((s->translation - t).norm(), 1e-9);
  EXPECT_EQ(s->scale, 1.0);
  for (int i = 0; i < 40; ++i) EXPECT_LT(((*s) * Eigen::Vector3d(est.col(i)) - ref.col(i)).norm(), 1e-9);
}

TEST(Umeyama, Sim3RecoversAScaleOfTwo) {
  // ref = 2 R est + t: the estimate is half the size of the reference.
  const Eigen::Matrix3Xd ref = helix(30);
  const Eigen::Matrix3d R = rotZ(-0.7) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d t(-3, 4, 0.5);
  const Eigen::Matrix3Xd est = 0.5 * R.transpose() * (ref.colwise() - t);
  const auto s = eval::umeyama(est, ref, true);
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->scale, 2.0, 1e-9);
  EXPECT_LT((s->rotation - R).norm(), 1e-9);
  EXPECT_LT((s->translation - t).norm(), 1e-9);
  // Without scale the fit keeps scale 1 and leaves a residual.
  const auto se3 = eval::umeyama(est, ref, false);
  ASSERT_TRUE(se3);
  EXPECT_EQ(se3->scale, 1.0);
  double residual = 0;
  for (int i = 0; i < 30; ++i) residual += ((*se3) * Eigen::Vector3d(est.col(i)) - ref.col(i)).norm() / 30;
  EXPECT_GT(residual, 1.0);
}

TEST(Umeyama, ReturnsAProperRotationForMirroredPoints) {
  Eigen::Matrix3Xd ref = helix(20), est = ref;
  est.row(2) *= -1;  // a reflection cannot be fitted by a rotation
  const auto s = eval::umeyama(est, ref, false);
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->rotation.determinant(), 1.0, 1e-12);
}

TEST(Umeyama, CollinearOrCoincidentPointsAreDegenerate) {
  Eigen::Matrix3Xd line(3, 10);
  for (int i = 0; i < 10; ++i) line.col(i) = Eigen::Vector3d(i, 0.1 * i, 0);
  EXPECT_FALSE(eval::umeyama(line, line, true));
  EXPECT_FALSE(eval::umeyama(line, line, false));
  EXPECT_FALSE(eval::umeyama(Eigen::Matrix3Xd::Ones(3, 5), Eigen::Matrix3Xd::Ones(3, 5), false));
  EXPECT_FALSE(eval::umeyama(helix(1), helix(1), false));
}

TEST(Alignment, DegenerateSim3IsAnErrorNamingTheEstimate) {
  std::vector<core::Pose3> line;
  for (int i = 0; i < 10; ++i) line.push_back(core::makePose3(i, 0, 0, 0, 0, 0));
  try {
    eval::alignmentOf(line, line, eval::AlignMode::Sim3, "slam/odometry.tum");
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.file(), "slam/odometry.tum");
    EXPECT_NE(std::string(e.what()).find("on one line"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sim3"), std::string::npos) << e.what();
  }
  // None and origin need no spread.
  EXPECT_NO_THROW(eval::alignmentOf(line, line, eval::AlignMode::None));
  EXPECT_NO_THROW(eval::alignmentOf(line, line, eval::AlignMode::Origin));
}

TEST(Alignment, OriginPutsTheEstimatesFirstPoseOnTheReferencesFirstPose) {
  const core::Pose3 ref0 = core::makePose3(200, 3, 1.5, 0.01, -0.02, 0.4);
  const core::Pose3 est0 = core::makePose3(0.1, 0, 0, 0, 0, -0.1);
  const Similarity s = eval::originAlignment(ref0, est0);
  EXPECT_LT((s.apply(est0).matrix() - ref0.matrix()).norm(), 1e-12);
  // A later pose keeps its offset from the first in the first pose's frame.
  const core::Pose3 est1 = est0 * core::makePose3(1, 0, 0, 0, 0, 0);
  EXPECT_LT((s.apply(est1).translation() - (ref0 * core::makePose3(1, 0, 0, 0, 0, 0)).translation()).norm(), 1e-12);
}

TEST(Alignment, ModesHaveTheirCliNames) {
  for (const char* n : {"none", "origin", "se3", "sim3"}) EXPECT_STREQ(eval::toString(eval::alignModeOf(n)), n);
  EXPECT_THROW(eval::alignModeOf("SE3"), std::invalid_argument);
}

TEST(Alignment, Sim3AppliesScaleToPositionsOnly) {
  Similarity s;
  s.scale = 2;
  s.rotation = rotZ(M_PI / 2);
  s.translation = Eigen::Vector3d(1, 0, 0);
  const core::Pose3 p = s.apply(core::makePose3(1, 0, 0, 0, 0, 0.3));
  EXPECT_LT((p.translation() - Eigen::Vector3d(1, 2, 0)).norm(), 1e-12);
  EXPECT_NEAR(core::yawOf(p), M_PI / 2 + 0.3, 1e-12);
  EXPECT_NEAR(p.linear().determinant(), 1.0, 1e-12);
}
