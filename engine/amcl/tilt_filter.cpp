#include "engine/amcl/tilt_filter.hpp"

#include <cmath>

#include "engine/core/pose.hpp"

namespace adit::amcl {

namespace {
constexpr double kGravity = 9.81;
}

Eigen::Matrix3d withoutYaw(const Eigen::Matrix3d& R) {
  const core::RollPitchYaw rpy = core::rollPitchYaw(R);
  return core::rotationFromRpy(rpy.roll, rpy.pitch, 0.0);
}

TiltFilter::TiltFilter(const TiltParams& p, const Eigen::Matrix3d& bodyFromImu)
    : p_(p), imu_from_body_(bodyFromImu.transpose()) {}

void TiltFilter::add(const core::ImuSample& s, const Eigen::Vector3d& motionAccel) {
  // Specific force less the vehicle's own acceleration: what gravity alone would give (up).
  const Eigen::Vector3d up = s.linear_acceleration - imu_from_body_ * motionAccel;
  if (!started_) {
    if (up.norm() < 1e-6) return;
    // Roll and pitch from the accelerometer; yaw zero.
    q_ = Eigen::Quaterniond::FromTwoVectors(up.normalized(), Eigen::Vector3d::UnitZ());
    last_ = s.stamp, started_ = true;
    return;
  }
  const double dt = (s.stamp - last_).seconds();
  last_ = s.stamp;
  if (!(dt > 0) || dt > 1.0) return;  // out of order or a gap: keep the attitude, skip the step
  Eigen::Vector3d w = s.angular_velocity - bias_;
  if (std::abs(up.norm() - kGravity) < p_.accel_gate * kGravity) {
    const double kP = 1.0 / p_.time_constant, kI = kP / p_.bias_time_constant;
    const Eigen::Vector3d predicted = q_.conjugate() * Eigen::Vector3d::UnitZ();  // up in the IMU frame
    const Eigen::Vector3d e = up.normalized().cross(predicted);
    w += kP * e;
    bias_ -= kI * e * dt;
  }
  const Eigen::Vector3d dtheta = w * dt;
  const double angle = dtheta.norm();
  if (angle > 0) q_ = (q_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle, dtheta / angle))).normalized();
}

Eigen::Matrix3d TiltFilter::tilt() const { return withoutYaw(q_.toRotationMatrix() * imu_from_body_); }

}  // namespace adit::amcl
