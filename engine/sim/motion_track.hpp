#pragma once
// The true motion of one rigid body, sampled densely at a fixed rate (default 1 kHz).
// Sensors are simulated from it: a LiDAR point takes the pose at its own time, the IMU
// takes velocity, acceleration and angular rate. Poses between samples are
// interpolated (linear + SLERP); derivatives are central differences of the samples, so
// a track must be smooth (C1 at least) for the IMU to be meaningful. The one exception
// is a jump (a kidnapped vehicle put down elsewhere while at rest): poses are not
// interpolated and derivatives are not differenced across it, so the sensors see the
// new place but no motion.

#include <Eigen/Core>
#include <vector>

#include "engine/core/pose.hpp"
#include "engine/core/stamp.hpp"
#include "engine/core/trajectory.hpp"

namespace adit::sim {

class MotionTrack {
 public:
  MotionTrack() = default;
  /// `jumps`: sorted indices of the first sample after each jump.
  MotionTrack(core::Stamp start, double dt_s, std::vector<core::Pose3> poses, std::vector<std::size_t> jumps = {});

  core::Stamp startTime() const { return start_; }
  core::Stamp endTime() const;
  double dt() const { return dt_; }
  std::size_t size() const { return poses_.size(); }
  const std::vector<core::Pose3>& samples() const { return poses_; }
  bool covers(core::Stamp t) const { return t >= startTime() && t <= endTime(); }
  const std::vector<std::size_t>& jumps() const { return jumps_; }
  /// Whether samples i - 1 and i lie on two sides of a jump.
  bool jumpsAt(std::size_t i) const;

  /// Pose at t (clamped to the track's span).
  core::Pose3 poseAt(core::Stamp t) const;
  /// Linear velocity and acceleration in the world frame [m/s], [m/s^2].
  Eigen::Vector3d velocityAt(core::Stamp t) const;
  Eigen::Vector3d accelerationAt(core::Stamp t) const;
  /// Angular velocity in the body frame [rad/s].
  Eigen::Vector3d angularVelocityAt(core::Stamp t) const;

  /// Every k-th sample as a trajectory (for ground-truth TUM files).
  core::Trajectory toTrajectory(double rate_hz) const;
  /// The same motion seen by a frame rigidly attached to the body: T_world_frame = T_world_body * T_body_frame.
  MotionTrack attached(const core::Pose3& T_body_frame) const;

 private:
  double sampleIndex(core::Stamp t) const;
  // The sample pair [i, i + 1] to difference near fractional index s, not across a jump.
  std::size_t segmentAt(double s) const;
  core::Stamp start_;
  double dt_ = 1e-3;
  std::vector<core::Pose3> poses_;
  std::vector<std::size_t> jumps_;
};

}  // namespace adit::sim
