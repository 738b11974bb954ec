#pragma once
// The filter state of the LiDAR-inertial odometry: IMU pose in the world (gravity
// aligned, z up), velocity, biases and gravity, with the 18 x 18 covariance of its error
// state [rotation, position, velocity, gyro bias, accel bias, gravity] (rotation error on
// the right: R = R_hat Exp(dtheta)).

#include <Eigen/Core>

#include "engine/core/stamp.hpp"
#include "engine/lio/so3.hpp"

namespace adit::lio {

using Matrix18 = Eigen::Matrix<double, 18, 18>;
using Vector18 = Eigen::Matrix<double, 18, 1>;

struct LioState {
  core::Stamp stamp;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d bg = Eigen::Vector3d::Zero();
  Eigen::Vector3d ba = Eigen::Vector3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d(0, 0, -9.81);
  Matrix18 P = Matrix18::Identity() * 1e-4;

  /// this ⊞ d
  LioState plus(const Vector18& d) const {
    LioState s = *this;
    s.R = R * expSO3(d.segment<3>(0));
    s.p += d.segment<3>(3);
    s.v += d.segment<3>(6);
    s.bg += d.segment<3>(9);
    s.ba += d.segment<3>(12);
    s.g += d.segment<3>(15);
    return s;
  }
  /// this ⊟ other
  Vector18 minus(const LioState& o) const {
    Vector18 d;
    d << logSO3(o.R.transpose() * R), p - o.p, v - o.v, bg - o.bg, ba - o.ba, g - o.g;
    return d;
  }
};

}  // namespace adit::lio
