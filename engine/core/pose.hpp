#pragma once
// Poses. Pose3 is an Eigen rigid transform (Isometry3d) with a few helpers; Pose2 is
// a planar pose (x [m], y [m], yaw [rad] wrapped to (-pi, pi]). toPose2 flattens a 3D
// pose the way the room-and-pillar paper does: z, roll and pitch are dropped, yaw is kept.

#include <Eigen/Geometry>

namespace adit::core {

using Pose3 = Eigen::Isometry3d;

/// Wraps an angle to (-pi, pi].
double wrapAngle(double a);

/// Z-Y-X Euler angles (yaw about z, then pitch about y, then roll about x) [rad].
struct RollPitchYaw {
  double roll = 0, pitch = 0, yaw = 0;
};
RollPitchYaw rollPitchYaw(const Eigen::Matrix3d& R);
Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw);
Pose3 makePose3(const Eigen::Vector3d& t, const Eigen::Quaterniond& q);
Pose3 makePose3(double x, double y, double z, double roll, double pitch, double yaw);

/// Yaw of the rotation's x axis projected onto the horizontal plane [rad]. Stays well
/// defined for any roll and pitch below 90 degrees.
double yawOf(const Pose3& T);

/// Interpolates translation linearly and rotation by SLERP; t in [0, 1] (values
/// outside extrapolate linearly / along the same great circle).
Pose3 interpolate(const Pose3& a, const Pose3& b, double t);

struct Pose2 {
  double x = 0, y = 0, yaw = 0;

  Pose2() = default;
  Pose2(double x_, double y_, double yaw_);

  /// this ∘ other: other expressed in this frame, mapped to the parent frame.
  Pose2 operator*(const Pose2& other) const;
  Pose2 inverse() const;
  Eigen::Vector2d operator*(const Eigen::Vector2d& p) const;
  Eigen::Vector2d translation() const { return {x, y}; }
};

/// Planar difference a^-1 ∘ b, yaw wrapped.
Pose2 between(const Pose2& a, const Pose2& b);

/// Flattens: keeps x, y and the yaw of the x axis; drops z, roll, pitch.
Pose2 toPose2(const Pose3& T);
/// Lifts to 3D with z = 0, roll = pitch = 0.
Pose3 toPose3(const Pose2& p);

}  // namespace adit::core
