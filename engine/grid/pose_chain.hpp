#pragma once
// The pose of each 2D LiDAR at any time, from a trajectory of one body of the vehicle:
// world <- trajectory frame (interpolated, gaps longer than max_gap refused) <- laser,
// composed through /tf_static and, when the laser sits on another body (the rear body
// of an articulated LHD), through the joint angle read from the log's JointState topic:
//   base <- joint (static) * Rz(q(t)) * child link <- laser (static),
// with q = yaw(child body) - yaw(base body). A rigid vehicle needs no joint. Errors are
// core::Error naming the log and the frame or topic that is missing.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/pose.hpp"
#include "engine/core/trajectory.hpp"
#include "engine/core/transform_tree.hpp"
#include "engine/grid/grid_params.hpp"

namespace adit::io {
class LogReader;
}

namespace adit::grid {

/// The frame a trajectory from `adit slam` refers to: the root of the 3D LiDAR's /tf_static
/// tree, or if the log has no PointCloud2 topic the root of the IMU's tree, or if it has
/// no Imu topic either the root of the first laser's tree.
std::string defaultBaseFrame(const io::LogReader& log, const std::vector<std::string>& laserTopics);

class PoseChain {
 public:
  /// Resolves the mounts of the lasers on `laserTopics` (frames from their first message)
  /// relative to `trajectoryFrame`, reading the joint states when a joint is needed.
  PoseChain(const io::LogReader& log, core::Trajectory trajectory, const std::string& trajectoryFrame,
            const std::vector<std::string>& laserTopics, const PoseChainParams& p);

  const std::string& baseFrame() const { return base_; }
  const core::Trajectory& trajectory() const { return trajectory_; }
  bool usesJoint() const { return !joint_.empty(); }

  /// Pose of the trajectory's frame at t; nullopt outside the trajectory or inside a gap.
  std::optional<core::Pose3> basePose(core::Stamp t) const;
  /// base <- laser at t. Throws core::Error for a frame that was not resolved.
  core::Pose3 baseFromLaser(const std::string& laserFrame, core::Stamp t) const;
  /// World pose of the laser: 3D (world <- base * base <- laser) ...
  std::optional<core::Pose3> laserPose3(const std::string& laserFrame, core::Stamp t) const;
  /// ... and as the paper flattens it: toPose2(world <- base) * toPose2(base <- laser).
  std::optional<core::Pose2> laserPose2(const std::string& laserFrame, core::Stamp t) const;
  /// Joint angle at t (linear interpolation, held at the ends) [rad]; 0 without a joint.
  double jointAngle(core::Stamp t) const;

 private:
  struct Mount {
    bool via_joint = false;
    core::Pose3 base_from_laser = core::Pose3::Identity();   ///< static case
    core::Pose3 child_from_laser = core::Pose3::Identity();  ///< joint case: child link <- laser
  };
  void resolve(const std::string& frame);

  std::string log_path_;
  core::Trajectory trajectory_;
  std::string base_;
  core::TransformTree tree_;
  PoseChainParams params_;
  std::map<std::string, Mount> mounts_;
  std::string joint_;
  core::Pose3 base_from_joint_ = core::Pose3::Identity();
  std::vector<core::Stamp> joint_stamps_;
  std::vector<double> joint_q_;
};

}  // namespace adit::grid
