#include "engine/core/pose.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace adit::core;

TEST(Pose2, YawIsWrappedIntoMinusPiPi) {
  EXPECT_NEAR(Pose2(0, 0, 3 * M_PI / 2).yaw, -M_PI / 2, 1e-12);
  EXPECT_NEAR(Pose2(0, 0, -M_PI).yaw, M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(7 * M_PI), M_PI, 1e-9);
  EXPECT_NEAR(wrapAngle(-0.1), -0.1, 1e-15);
}

TEST(Pose2, ComposeThenInverseIsIdentity) {
  const Pose2 a(1.0, -2.0, 0.7), b(-0.3, 4.0, -2.9);
  const Pose2 id = a * b * b.inverse() * a.inverse();
  EXPECT_NEAR(id.x, 0, 1e-12);
  EXPECT_NEAR(id.y, 0, 1e-12);
  EXPECT_NEAR(id.yaw, 0, 1e-12);
  const Pose2 d = between(a, a * b);
  EXPECT_NEAR(d.x, b.x, 1e-12);
  EXPECT_NEAR(d.y, b.y, 1e-12);
  EXPECT_NEAR(d.yaw, b.yaw, 1e-12);
}

TEST(Pose2, TransformsAPointLikeTheMatchingPose3) {
  const Pose2 p(2.0, 1.0, M_PI / 2);
  const Eigen::Vector2d q = p * Eigen::Vector2d(1.0, 0.0);
  EXPECT_NEAR(q.x(), 2.0, 1e-12);
  EXPECT_NEAR(q.y(), 2.0, 1e-12);
  const Eigen::Vector3d q3 = toPose3(p) * Eigen::Vector3d(1.0, 0.0, 0.0);
  EXPECT_NEAR((q3.head<2>() - q).norm(), 0, 1e-12);
}

TEST(Pose3, RollPitchYawRoundTrip) {
  const Eigen::Matrix3d R = rotationFromRpy(0.1, -0.2, 2.5);
  const RollPitchYaw e = rollPitchYaw(R);
  EXPECT_NEAR(e.roll, 0.1, 1e-12);
  EXPECT_NEAR(e.pitch, -0.2, 1e-12);
  EXPECT_NEAR(e.yaw, 2.5, 1e-12);
}

TEST(Pose3, FlatteningDropsZRollPitchAndKeepsYaw) {
  const Pose3 T = makePose3(3.0, 4.0, 2.5, 0.05, -0.08, 1.2);
  const Pose2 p = toPose2(T);
  EXPECT_DOUBLE_EQ(p.x, 3.0);
  EXPECT_DOUBLE_EQ(p.y, 4.0);
  // Yaw of the projected x axis equals the Z-Y-X yaw for any roll and pitch.
  EXPECT_NEAR(p.yaw, 1.2, 1e-12);
  const Pose3 back = toPose3(p);
  EXPECT_DOUBLE_EQ(back.translation().z(), 0.0);
  EXPECT_NEAR(rollPitchYaw(back.linear()).pitch, 0.0, 1e-12);
}

TEST(Pose3, InterpolationIsLinearInTranslationAndSlerpInRotation) {
  const Pose3 a = makePose3(0, 0, 0, 0, 0, 0);
  const Pose3 b = makePose3(2, 4, -2, 0, 0, 1.0);
  const Pose3 m = interpolate(a, b, 0.25);
  EXPECT_NEAR((m.translation() - Eigen::Vector3d(0.5, 1.0, -0.5)).norm(), 0, 1e-12);
  EXPECT_NEAR(yawOf(m), 0.25, 1e-12);
  EXPECT_TRUE(interpolate(a, b, 1.0).isApprox(b, 1e-12));
}

TEST(Pose3, CompositionMatchesMatrixProduct) {
  const Pose3 a = makePose3(1, 2, 3, 0.1, 0.2, 0.3);
  const Pose3 b = makePose3(-1, 0.5, 2, -0.3, 0.1, -1.0);
  const Eigen::Matrix4d m = a.matrix() * b.matrix();
  EXPECT_TRUE((a * b).matrix().isApprox(m, 1e-12));
  EXPECT_TRUE((a * a.inverse()).isApprox(Pose3::Identity(), 1e-12));
}
