#include "engine/sim/wheel_odometry.hpp"

#include <cmath>

#include "engine/sim/noise.hpp"

namespace adit::sim {

std::vector<core::OdometrySample> simulateWheelOdometry(const WheelOdometrySpec& spec, const LhdMotion& motion,
                                                        std::uint64_t seed) {
  const MotionTrack& rear = motion.rear;
  const double dt = rear.dt();
  const auto every = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(1.0 / (spec.rate_hz * dt))));
  Rng rng(seed);
  std::vector<core::OdometrySample> out;
  double x = 0, y = 0, yaw = 0;
  double speedNoise = 0, yawNoise = 0;  // held for one publishing period, like a filtered encoder
  double lastYaw = core::yawOf(rear.samples().front());
  for (std::size_t i = 0; i < rear.size(); ++i) {
    const double trueYaw = core::yawOf(rear.samples()[i]);
    // A teleport is no rotation of the vehicle: the odometry keeps integrating through it.
    const double yawRate = i == 0 || rear.jumpsAt(i) ? 0.0 : core::wrapAngle(trueYaw - lastYaw) / dt;
    lastYaw = trueYaw;
    if (i % every == 0) {
      speedNoise = spec.speed_noise * rng.gaussian();
      yawNoise = spec.yaw_rate_noise * rng.gaussian();
    }
    const double v =
        motion.wheel_speed[i] * (1.0 + spec.speed_scale_error) + (motion.wheel_speed[i] != 0 ? speedNoise : 0.0);
    const double w = yawRate * (1.0 + spec.yaw_rate_scale_error) + (motion.wheel_speed[i] != 0 ? yawNoise : 0.0);
    if (i > 0) {
      yaw = core::wrapAngle(yaw + w * dt);
      x += v * std::cos(yaw) * dt;
      y += v * std::sin(yaw) * dt;
    }
    if (i % every != 0) continue;
    core::OdometrySample s;
    s.stamp = rear.startTime() + core::Duration::fromSeconds(dt * static_cast<double>(i));
    s.frame_id = spec.frame_id;
    s.child_frame_id = spec.child_frame_id;
    s.pose = core::makePose3(x, y, 0, 0, 0, yaw);
    s.twist << v, 0, 0, 0, 0, w;
    // Diagonal covariances that grow with nothing in particular: what typical drivers publish.
    s.pose_covariance.diagonal() << 0.01, 0.01, 1e6, 1e6, 1e6, 0.005;
    s.twist_covariance.diagonal() << spec.speed_noise * spec.speed_noise + 1e-6, 1e-4, 1e6, 1e6, 1e6,
        spec.yaw_rate_noise * spec.yaw_rate_noise + 1e-8;
    out.push_back(s);
  }
  return out;
}

}  // namespace adit::sim
