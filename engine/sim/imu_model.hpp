#pragma once
// IMU model: specific force and angular rate of a frame rigidly attached to a moving
// body, with white noise and bias random walk (defaults of a consumer MEMS unit) and
// gravity included, sampled at a fixed rate.

#include <string>
#include <vector>

#include "engine/core/sensor_data.hpp"
#include "engine/sim/motion_track.hpp"

namespace adit::sim {

struct ImuSpec {
  double rate_hz = 200;
  double gyro_noise_density = 1.7e-4;                       ///< [rad/s/sqrt(Hz)]
  double accel_noise_density = 2.0e-3;                      ///< [m/s^2/sqrt(Hz)]
  double gyro_bias_walk = 2.0e-5;                           ///< [rad/s^2/sqrt(Hz)]
  double accel_bias_walk = 3.0e-4;                          ///< [m/s^3/sqrt(Hz)]
  std::vector<double> gyro_bias = {0.002, -0.0015, 0.001};  ///< [rad/s] at the start
  std::vector<double> accel_bias = {0.04, -0.03, 0.05};     ///< [m/s^2] at the start
  double gravity = 9.81;                                    ///< [m/s^2]
  std::string topic = "/imu";
  std::string frame_id = "imu_link";
  std::vector<double> mount = {0, 0, 0, 0, 0, 0};  ///< x y z [m] roll pitch yaw [deg] in the body frame

  template <class V>
  void visit(V& v) {
    v.field("rate_hz", rate_hz, {"Hz", "sample rate", 10, 2000});
    v.field("gyro_noise_density", gyro_noise_density, {"rad/s/sqrt(Hz)", "gyro white noise", 0, 1});
    v.field("accel_noise_density", accel_noise_density, {"m/s^2/sqrt(Hz)", "accelerometer white noise", 0, 10});
    v.field("gyro_bias_walk", gyro_bias_walk, {"rad/s^2/sqrt(Hz)", "gyro bias random walk", 0, 1});
    v.field("accel_bias_walk", accel_bias_walk, {"m/s^3/sqrt(Hz)", "accelerometer bias random walk", 0, 10});
    v.field("gyro_bias", gyro_bias, {"rad/s", "initial gyro bias x y z", -1, 1});
    v.field("accel_bias", accel_bias, {"m/s^2", "initial accelerometer bias x y z", -5, 5});
    v.field("gravity", gravity, {"m/s^2", "gravity magnitude", 9.7, 9.9});
    v.field("topic", topic, {"", "ROS topic"});
    v.field("frame_id", frame_id, {"", "sensor frame"});
    v.field("mount", mount, {"m, deg", "x y z roll pitch yaw in the body frame"});
  }
};

/// Samples from `from` to `to` (inclusive of the first sample) of the IMU on `body`.
/// Also returns the true biases at each sample if `trueBiases` is given (gyro, accel).
std::vector<core::ImuSample> simulateImu(
    const ImuSpec& spec, const MotionTrack& body, core::Stamp from, core::Stamp to, std::uint64_t seed,
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>* trueBiases = nullptr);

}  // namespace adit::sim
