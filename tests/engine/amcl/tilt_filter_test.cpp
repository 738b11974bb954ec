#include "engine/amcl/tilt_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/pose.hpp"

namespace adit::amcl {
namespace {

constexpr double kDeg = M_PI / 180, kG = 9.81;

// An IMU sample of a body at rest with attitude `R` (level <- body), the IMU aligned with the
// body, its gyro reading `gyroBias`.
core::ImuSample still(double t, const Eigen::Matrix3d& R, const Eigen::Vector3d& gyroBias) {
  core::ImuSample s;
  s.stamp = core::Stamp::fromSeconds(100 + t);
  s.linear_acceleration = R.transpose() * Eigen::Vector3d(0, 0, kG);
  s.angular_velocity = gyroBias;
  return s;
}

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

}  // namespace

TEST(TiltFilter, FirstSampleSetsRollAndPitchFromGravity) {
  TiltFilter f(TiltParams{}, Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d R = core::rotationFromRpy(2 * kDeg, -3 * kDeg, 0.7);
  f.add(still(0, R, Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero());
  ASSERT_TRUE(f.started());
  EXPECT_LT(angleBetween(f.tilt(), withoutYaw(R)), 1e-6);
}

TEST(TiltFilter, ConvergesFromAWrongStartAndLearnsTheGyroBias) {
  TiltParams p;  // time constant 2 s
  TiltFilter f(p, Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d truth = core::rotationFromRpy(-2 * kDeg, 1.5 * kDeg, 0);
  const Eigen::Vector3d bias(0.002, -0.0015, 0.001);  // a consumer unit's, as the flight
  f.add(still(0, core::rotationFromRpy(3 * kDeg, 2 * kDeg, 0), bias), Eigen::Vector3d::Zero());  // 5 deg off
  for (int i = 1; i <= 200 * 300; ++i) f.add(still(i / 200.0, truth, bias), Eigen::Vector3d::Zero());
  EXPECT_LT(angleBetween(f.tilt(), truth), 0.02 * kDeg);
  EXPECT_NEAR(f.gyroBias().x(), bias.x(), 2e-4);
  EXPECT_NEAR(f.gyroBias().y(), bias.y(), 2e-4);
}

TEST(TiltFilter, TheVehiclesOwnAccelerationIsNotTakenForTilt) {
  // Level, braking at 1 m/s^2 for 3 s: the accelerometer alone would read 5.8 deg of pitch.
  TiltFilter told(TiltParams{}, Eigen::Matrix3d::Identity()), blind(TiltParams{}, Eigen::Matrix3d::Identity());
  const Eigen::Vector3d braking(-1.0, 0, 0);
  for (int i = 0; i <= 200 * 3; ++i) {
    core::ImuSample s = still(i / 200.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
    s.linear_acceleration += braking;
    told.add(s, braking);
    blind.add(s, Eigen::Vector3d::Zero());
  }
  EXPECT_LT(angleBetween(told.tilt(), Eigen::Matrix3d::Identity()), 0.01 * kDeg);
  EXPECT_GT(angleBetween(blind.tilt(), Eigen::Matrix3d::Identity()), 3 * kDeg);
}

TEST(TiltFilter, ABumpBeyondTheGateDoesNotPullTheAttitude) {
  TiltFilter f(TiltParams{}, Eigen::Matrix3d::Identity());
  f.add(still(0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero());
  for (int i = 1; i <= 40; ++i) {  // 0.2 s of a 5 m/s^2 sideways jolt: the specific force is 1.2 m/s^2 longer than g
    core::ImuSample s = still(i / 200.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
    s.linear_acceleration.y() += 5.0;
    f.add(s, Eigen::Vector3d::Zero());
  }
  EXPECT_LT(angleBetween(f.tilt(), Eigen::Matrix3d::Identity()), 1e-9);
}

TEST(TiltFilter, TheImuMountIsTurnedIntoTheBodyFrame) {
  // The IMU sits yawed 90 deg on a body that is pitched 2 deg nose up.
  const Eigen::Matrix3d bodyFromImu = core::rotationFromRpy(0, 0, M_PI / 2);
  const Eigen::Matrix3d body = core::rotationFromRpy(0, -2 * kDeg, 0);
  TiltFilter f(TiltParams{}, bodyFromImu);
  f.add(still(0, body * bodyFromImu, Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero());
  EXPECT_LT(angleBetween(f.tilt(), body), 1e-6);
}

}  // namespace adit::amcl
