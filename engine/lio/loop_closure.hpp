#pragma once
// Loop closure over keyframes: candidates by position (keyframes within a radius that
// were passed long enough ago along the path), verified by point-to-plane ICP of the
// keyframe's cloud against the candidate's local submap, accepted only with a small RMS
// residual and a high inlier share.

#include <vector>

#include "engine/core/progress.hpp"

#include "engine/core/pose.hpp"
#include "engine/core/stamp.hpp"
#include "engine/lio/lio_params.hpp"

namespace adit::lio {

struct Keyframe {
  core::Stamp stamp;
  core::Pose3 pose;                     ///< T_world_imu from the odometry
  std::vector<Eigen::Vector3d> points;  ///< deskewed scan points in the IMU frame
  double path = 0;                      ///< [m] travelled when it was taken
};

struct LoopClosure {
  std::size_t from = 0, to = 0;  ///< candidate (older) and current keyframe
  core::Pose3 relative;          ///< T_from^-1 T_to after registration
  double fitness = 0;            ///< [m] RMS point-to-plane residual
  double inlier_ratio = 0;
};

struct LoopSearchReport {
  std::size_t candidates = 0, accepted = 0, rejected = 0;
};

/// Finds and verifies loops among all keyframes (offline, after the odometry ran). With a
/// progress, counts the keyframes and stops at a cancel request (core::Cancelled).
std::vector<LoopClosure> findLoops(const std::vector<Keyframe>& keyframes, const LoopClosureParams& params,
                                   LoopSearchReport& report, core::Progress* progress = nullptr);

/// Point-to-plane ICP of `source` (in the world, with initial guess `guess` applied)
/// against a map of `target` world points. Returns the correction to left-multiply.
struct IcpResult {
  core::Pose3 correction = core::Pose3::Identity();
  double fitness = 1e9;
  double inlier_ratio = 0;
};
IcpResult icpPointToPlane(const std::vector<Eigen::Vector3d>& sourceWorld, const std::vector<Eigen::Vector3d>& target,
                          double spacing, int iterations);

}  // namespace adit::lio
