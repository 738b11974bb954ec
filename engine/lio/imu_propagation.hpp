#pragma once
// Forward propagation of the state and its covariance through IMU samples, keeping the
// pose at every sample so that each LiDAR point can be moved to the scan's end time
// (the backward propagation FAST-LIO uses for deskewing).

#include <vector>

#include "engine/core/sensor_data.hpp"
#include "engine/lio/lio_params.hpp"
#include "engine/lio/lio_state.hpp"

namespace adit::lio {

/// The IMU pose at one instant of a sweep, and the motion that follows it.
struct MotionSample {
  double t = 0;                                     ///< [s] relative to the sweep's reference time
  Eigen::Matrix3d R;                                ///< IMU orientation
  Eigen::Vector3d p, v;                             ///< position, velocity (world)
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();  ///< bias-corrected angular rate (IMU frame)
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();    ///< world acceleration (gravity included)
};

/// Propagates `state` to `until` with the IMU samples in (state.stamp, until]; the last
/// sample is held up to `until`. Appends one MotionSample per step (times relative to
/// `reference`). Returns the number of samples used.
std::size_t propagate(LioState& state, const std::vector<core::ImuSample>& imu, core::Stamp until,
                      const OdometryParams& params, core::Stamp reference, std::vector<MotionSample>& motion);

/// Pose (R, p) at time t within the recorded motion (extrapolating from the sample before t).
void poseAt(const std::vector<MotionSample>& motion, double t, Eigen::Matrix3d& R, Eigen::Vector3d& p);

}  // namespace adit::lio
