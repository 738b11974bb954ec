#pragma once
// Roll and pitch of a vehicle body from its IMU, for the 2D beams: a Mahony complementary
// filter (Mahony, Hamel, Pflimlin 2008, the passive form with gyro bias estimation). The
// gyro carries the attitude; the accelerometer, less the vehicle's own acceleration along
// the floor (forward speed change and the turn's centripetal part, from the odometry),
// pulls it toward gravity with time constant `time_constant`, and bumps that change the
// specific force by more than `accel_gate` are not used. Yaw is free and meaningless here.
// A 2D LiDAR on a mast 2.8 m above the axle moves 0.15 m sideways at 3 deg of roll: this
// is what puts the beams where the tilted laser fired them.

#include <Eigen/Geometry>

#include "engine/amcl/amcl_params.hpp"
#include "engine/core/sensor_data.hpp"

namespace adit::amcl {

class TiltFilter {
 public:
  /// `bodyFromImu`: rotation body <- IMU (from /tf_static).
  TiltFilter(const TiltParams& p, const Eigen::Matrix3d& bodyFromImu);

  /// One IMU sample; `motionAccel`: the body's own acceleration in the body frame [m/s^2]
  /// (gravity not included), zero when unknown. The first sample sets the attitude from
  /// the accelerometer alone.
  void add(const core::ImuSample& s, const Eigen::Vector3d& motionAccel);

  bool started() const { return started_; }
  /// The body's attitude with the yaw taken out (level frame that turns with the body <- body).
  Eigen::Matrix3d tilt() const;
  const Eigen::Vector3d& gyroBias() const { return bias_; }

 private:
  TiltParams p_;
  Eigen::Matrix3d imu_from_body_;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();  ///< level <- IMU
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  core::Stamp last_;
  bool started_ = false;
};

/// Rotation with the same roll and pitch (Z-Y-X) and zero yaw.
Eigen::Matrix3d withoutYaw(const Eigen::Matrix3d& R);

}  // namespace adit::amcl
