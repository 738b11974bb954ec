#include "engine/core/pose.hpp"

#include <algorithm>
#include <cmath>

namespace adit::core {

double wrapAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0) a += 2.0 * M_PI;
  return a - M_PI;
}

RollPitchYaw rollPitchYaw(const Eigen::Matrix3d& R) {
  RollPitchYaw e;
  // R = Rz(yaw) Ry(pitch) Rx(roll)
  const double sp = std::clamp(-R(2, 0), -1.0, 1.0);
  e.pitch = std::asin(sp);
  if (std::abs(sp) < 1.0 - 1e-12) {
    e.roll = std::atan2(R(2, 1), R(2, 2));
    e.yaw = std::atan2(R(1, 0), R(0, 0));
  } else {  // gimbal lock: fold roll into yaw
    e.roll = 0;
    e.yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return e;
}

Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Pose3 makePose3(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
  Pose3 T = Pose3::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = t;
  return T;
}

Pose3 makePose3(double x, double y, double z, double roll, double pitch, double yaw) {
  Pose3 T = Pose3::Identity();
  T.linear() = rotationFromRpy(roll, pitch, yaw);
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

double yawOf(const Pose3& T) {
  const Eigen::Vector3d xAxis = T.linear().col(0);
  return std::atan2(xAxis.y(), xAxis.x());
}

Pose3 interpolate(const Pose3& a, const Pose3& b, double t) {
  const Eigen::Quaterniond qa(a.linear());
  const Eigen::Quaterniond qb(b.linear());
  Pose3 out = Pose3::Identity();
  out.linear() = qa.slerp(t, qb).toRotationMatrix();
  out.translation() = a.translation() + t * (b.translation() - a.translation());
  return out;
}

Pose2::Pose2(double x_, double y_, double yaw_) : x(x_), y(y_), yaw(wrapAngle(yaw_)) {}

Pose2 Pose2::operator*(const Pose2& o) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return Pose2(x + c * o.x - s * o.y, y + s * o.x + c * o.y, yaw + o.yaw);
}

Pose2 Pose2::inverse() const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return Pose2(-c * x - s * y, s * x - c * y, -yaw);
}

Eigen::Vector2d Pose2::operator*(const Eigen::Vector2d& p) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
}

Pose2 between(const Pose2& a, const Pose2& b) { return a.inverse() * b; }

Pose2 toPose2(const Pose3& T) { return Pose2(T.translation().x(), T.translation().y(), yawOf(T)); }

Pose3 toPose3(const Pose2& p) { return makePose3(p.x, p.y, 0.0, 0.0, 0.0, p.yaw); }

}  // namespace adit::core
