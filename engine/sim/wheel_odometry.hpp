#pragma once
// Wheel odometry of the LHD as its drive-line encoder and articulation sensor report it:
// the rear body's planar motion integrated from the measured wheel speed (with a scale
// error and noise; wheel slip makes it overshoot while the bucket pushes into a pile)
// and the measured yaw rate (with a scale error and noise). Published in the "odom"
// frame, which starts at the rear body's first pose. A kidnapped vehicle's jump (a
// teleport) is not seen: the odometry pose stays continuous while the truth jumps.

#include <string>
#include <vector>

#include "engine/core/sensor_data.hpp"
#include "engine/sim/lhd_motion.hpp"

namespace adit::sim {

struct WheelOdometrySpec {
  double rate_hz = 20;
  double speed_scale_error = 0.015;  ///< relative error of the wheel speed
  double speed_noise = 0.02;         ///< [m/s] per sample
  double yaw_rate_scale_error = 0.01;
  double yaw_rate_noise = 0.004;  ///< [rad/s] per sample
  std::string topic = "/odom";
  std::string frame_id = "odom";
  std::string child_frame_id = "rear_body";

  template <class V>
  void visit(V& v) {
    v.field("rate_hz", rate_hz, {"Hz", "publishing rate", 1, 200});
    v.field("speed_scale_error", speed_scale_error, {"", "relative wheel speed error", -0.5, 0.5});
    v.field("speed_noise", speed_noise, {"m/s", "wheel speed noise (1 sigma)", 0, 1});
    v.field("yaw_rate_scale_error", yaw_rate_scale_error, {"", "relative yaw rate error", -0.5, 0.5});
    v.field("yaw_rate_noise", yaw_rate_noise, {"rad/s", "yaw rate noise (1 sigma)", 0, 1});
    v.field("topic", topic, {"", "ROS topic"});
    v.field("frame_id", frame_id, {"", "odometry frame"});
    v.field("child_frame_id", child_frame_id, {"", "body frame"});
  }
};

std::vector<core::OdometrySample> simulateWheelOdometry(const WheelOdometrySpec& spec, const LhdMotion& motion,
                                                        std::uint64_t seed);

}  // namespace adit::sim
