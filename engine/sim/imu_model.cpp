#include "engine/sim/imu_model.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/sim/lidar_model.hpp"
#include "engine/sim/noise.hpp"

namespace adit::sim {

std::vector<core::ImuSample> simulateImu(const ImuSpec& spec, const MotionTrack& body, core::Stamp from, core::Stamp to,
                                         std::uint64_t seed,
                                         std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>* trueBiases) {
  if (spec.gyro_bias.size() != 3 || spec.accel_bias.size() != 3)
    throw std::invalid_argument("IMU biases need three numbers (x y z)");
  const MotionTrack imu = body.attached(mountPose(spec.mount));
  const double dt = 1.0 / spec.rate_hz;
  const double gyroSigma = spec.gyro_noise_density * std::sqrt(spec.rate_hz);
  const double accelSigma = spec.accel_noise_density * std::sqrt(spec.rate_hz);
  const double gyroWalk = spec.gyro_bias_walk * std::sqrt(dt);
  const double accelWalk = spec.accel_bias_walk * std::sqrt(dt);
  Eigen::Vector3d bg(spec.gyro_bias[0], spec.gyro_bias[1], spec.gyro_bias[2]);
  Eigen::Vector3d ba(spec.accel_bias[0], spec.accel_bias[1], spec.accel_bias[2]);
  const Eigen::Vector3d gravityUp(0, 0, spec.gravity);  // an accelerometer at rest reads +g upwards

  Rng rng(seed);
  const auto gauss3 = [&](double s) -> Eigen::Vector3d {
    return Eigen::Vector3d(rng.gaussian(), rng.gaussian(), rng.gaussian()) * s;
  };
  std::vector<core::ImuSample> out;
  const auto n = static_cast<std::size_t>(std::floor((to - from).seconds() / dt)) + 1;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const core::Stamp t = from + core::Duration::fromSeconds(static_cast<double>(k) * dt);
    const core::Pose3 T = imu.poseAt(t);
    core::ImuSample s;
    s.stamp = t;
    s.frame_id = spec.frame_id;
    s.angular_velocity = imu.angularVelocityAt(t) + bg + gauss3(gyroSigma);
    s.linear_acceleration = T.linear().transpose() * (imu.accelerationAt(t) + gravityUp) + ba + gauss3(accelSigma);
    out.push_back(s);
    if (trueBiases) trueBiases->emplace_back(bg, ba);
    bg += gauss3(gyroWalk);
    ba += gauss3(accelWalk);
  }
  return out;
}

}  // namespace adit::sim
