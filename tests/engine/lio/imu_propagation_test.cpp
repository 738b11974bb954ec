#include "engine/lio/imu_propagation.hpp"

#include <gtest/gtest.h>

#include "engine/sim/imu_model.hpp"
#include "engine/sim/motion_track.hpp"

using namespace adit;

namespace {

// Accelerating along x while turning and climbing: a C-infinity motion sampled at 1 kHz.
sim::MotionTrack curvedTrack() {
  std::vector<core::Pose3> poses;
  for (int i = 0; i <= 3000; ++i) {
    const double t = i * 1e-3;
    poses.push_back(
        core::makePose3(1.5 * t + 0.3 * t * t, 0.2 * std::sin(t), 0.1 * t, 0.02 * std::sin(2 * t), 0.01, 0.3 * t));
  }
  return sim::MotionTrack(core::Stamp::fromSeconds(10), 1e-3, poses);
}

}  // namespace

TEST(ImuPropagation, NoiseFreeImuReproducesTheTrueMotionOverAScan) {
  const sim::MotionTrack track = curvedTrack();
  sim::ImuSpec spec;
  spec.gyro_noise_density = spec.accel_noise_density = spec.gyro_bias_walk = spec.accel_bias_walk = 0;
  spec.gyro_bias = spec.accel_bias = {0, 0, 0};
  const auto imu = sim::simulateImu(spec, track, track.startTime(), track.endTime(), 1);

  const core::Stamp t0 = core::Stamp::fromSeconds(11.0), t1 = core::Stamp::fromSeconds(11.1);
  lio::LioState s;
  s.stamp = t0;
  const core::Pose3 T0 = track.poseAt(t0);
  s.R = T0.linear();
  s.p = T0.translation();
  s.v = track.velocityAt(t0);
  s.g = Eigen::Vector3d(0, 0, -9.81);
  std::vector<lio::MotionSample> motion;
  lio::propagate(s, imu, t1, lio::OdometryParams{}, t1, motion);
  const core::Pose3 T1 = track.poseAt(t1);
  EXPECT_LT((s.p - T1.translation()).norm(), 2e-4);
  EXPECT_LT(Eigen::AngleAxisd(s.R.transpose() * T1.linear()).angle(), 1e-4);
  // Every instant of the sweep, seen from the end pose, as deskewing uses it.
  for (double tau = -0.1; tau <= 0.0; tau += 0.01) {
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    lio::poseAt(motion, tau, R, p);
    const core::Pose3 truth = T1.inverse() * track.poseAt(t1 + core::Duration::fromSeconds(tau));
    const Eigen::Vector3d rel = s.R.transpose() * (p - s.p);
    EXPECT_LT((rel - truth.translation()).norm(), 2e-4) << "tau " << tau;
  }
}
