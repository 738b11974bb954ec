#include "tests/support/sample_bag.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "engine/core/angles.hpp"
#include "engine/core/pose.hpp"
#include "engine/core/sensor_data.hpp"

namespace adit::test {
namespace {

using namespace sample_bag;

core::Stamp at(double t) { return kStart + core::Duration::fromSeconds(t); }

/// Distance along the unit ray (from `o`, odom frame) to the corridor's walls, floor or
/// ceiling; +inf if none is hit.
double castRay(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = std::numeric_limits<double>::infinity();
  auto hit = [&](double dist) {
    if (dist > 1e-9) best = std::min(best, dist);
  };
  if (d.y() > 0) hit((kHalfWidth - o.y()) / d.y());
  if (d.y() < 0) hit((-kHalfWidth - o.y()) / d.y());
  if (d.z() > 0) hit((kCeiling - o.z()) / d.z());
  if (d.z() < 0) hit(-o.z() / d.z());
  return best;
}

// Extrinsics (base_link -> sensor).
const core::Pose3 kBaseToLidar = core::makePose3(0.5, 0, 2.0, 0, 0, 0);
const core::Pose3 kBaseToFront = core::makePose3(1.5, 0, 0.5, 0, 0, 0);
const core::Pose3 kBaseToRear = core::makePose3(-1.5, 0, 0.5, 0, 0, core::kPi);
const core::Pose3 kBaseToImu = core::makePose3(0, 0, 1.0, 0, 0, 0);

core::Pose3 baseAt(double t) { return core::makePose3(kSpeed * t, 0, 0, 0, 0, 0); }

core::LidarScan cloudAt(double t0) {
  core::LidarScan scan;
  scan.stamp = at(t0);
  scan.frame_id = "os_sensor";
  scan.layout = core::LidarLayout::Ouster;
  scan.height = kRings;
  scan.width = kColumns;
  for (std::uint32_t r = 0; r < kRings; ++r) {
    const double elevation = (-15.0 + 2.0 * r) * core::kRadPerDeg;
    for (std::uint32_t c = 0; c < kColumns; ++c) {
      const double dt = 0.1 * c / kColumns;  // columns fire across the 0.1 s sweep
      const double azimuth = 2 * core::kPi * c / kColumns;
      const core::Pose3 sensor = baseAt(t0 + dt) * kBaseToLidar;
      const Eigen::Vector3d d_s(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                std::sin(elevation));
      const double range = castRay(sensor.translation(), sensor.linear() * d_s);
      core::LidarPoint p;
      p.ring = static_cast<std::uint16_t>(r);
      p.time_offset = static_cast<float>(dt);
      if (range <= kLidarMaxRange) {  // else Ouster's no-return: (0, 0, 0)
        p.position = (range * d_s).cast<float>();
        p.intensity = static_cast<float>(1000.0 / (1.0 + range));
      }
      scan.points.push_back(p);
    }
  }
  return scan;
}

core::LaserScan2D laserAt(double t, const core::Pose3& base_to_laser, const char* frame, bool intensities) {
  core::LaserScan2D s;
  s.stamp = at(t);
  s.frame_id = frame;
  s.angle_min = static_cast<float>(-95.0 * core::kRadPerDeg);
  s.angle_max = static_cast<float>(95.0 * core::kRadPerDeg);
  s.angle_increment = static_cast<float>(0.25 * core::kRadPerDeg);
  s.scan_time = 0.04f;
  s.time_increment = 0.04f / 1440;
  s.range_min = 0.5f;
  s.range_max = 80.f;
  const core::Pose3 laser = baseAt(t) * base_to_laser;
  for (int b = 0; b < 761; ++b) {
    const double a = -95.0 * core::kRadPerDeg + b * 0.25 * core::kRadPerDeg;
    const double r = castRay(laser.translation(), laser.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0));
    const bool valid = r >= s.range_min && r <= s.range_max;
    s.ranges.push_back(valid ? static_cast<float>(r) : std::numeric_limits<float>::infinity());
    if (intensities) s.intensities.push_back(valid ? static_cast<float>(2000.0 / (1.0 + r)) : 0.f);
  }
  return s;
}

struct Event {
  core::Stamp receive;
  int order;  // ties: the order the events were made in
  std::function<void(io::LogWriter&)> write;
};

}  // namespace

void writeSampleBag(const std::string& path, io::BagCompression compression) {
  std::vector<Event> events;
  auto add = [&](double t, std::function<void(io::LogWriter&)> w) {
    events.push_back({at(t), static_cast<int>(events.size()), std::move(w)});
  };

  const std::vector<core::TransformStamped> statics = {{kStart, "base_link", "os_sensor", kBaseToLidar},
                                                       {kStart, "base_link", "laser_front", kBaseToFront},
                                                       {kStart, "base_link", "laser_rear", kBaseToRear},
                                                       {kStart, "base_link", "imu_link", kBaseToImu}};
  add(0.0, [statics](io::LogWriter& w) { w.write(kTfStaticTopic, kStart, statics); });

  for (std::size_t k = 0; k < kClouds; ++k) {
    const double t0 = 0.1 * k;
    add(t0 + 0.105,
        [t0](io::LogWriter& w) { w.write(kCloudTopic, at(t0 + 0.105), cloudAt(t0), io::CloudFieldLayout::Ouster); });
  }
  for (std::size_t i = 0; i < kImu; ++i) {
    const double t = 0.005 * i;
    core::ImuSample m;
    m.stamp = at(t);
    m.frame_id = "imu_link";
    m.has_orientation = false;
    m.linear_acceleration = {0.0, 0.0, 9.81 + 0.05 * std::sin(2 * core::kPi * 7.0 * t)};  // engine vibration
    add(t + 0.001, [m, t](io::LogWriter& w) { w.write(kImuTopic, at(t + 0.001), m); });
  }
  for (std::size_t j = 0; j < kScans; ++j) {
    const double t = 0.04 * j;
    add(t + 0.041, [t](io::LogWriter& w) {
      w.write(kScanFrontTopic, at(t + 0.041), laserAt(t, kBaseToFront, "laser_front", true));
    });
    add(t + 0.042, [t](io::LogWriter& w) {
      w.write(kScanRearTopic, at(t + 0.042), laserAt(t, kBaseToRear, "laser_rear", false));
    });
  }
  for (std::size_t m = 0; m < kOdom; ++m) {
    const double t = 0.05 * m;
    core::OdometrySample o;
    o.stamp = at(t);
    o.frame_id = "odom";
    o.child_frame_id = "base_link";
    o.pose = baseAt(t);
    o.twist << kSpeed, 0, 0, 0, 0, 0;
    o.pose_covariance = Eigen::Matrix<double, 6, 6>::Identity() * 1e-3;
    o.twist_covariance = Eigen::Matrix<double, 6, 6>::Identity() * 1e-4;
    add(t + 0.001, [o, t](io::LogWriter& w) { w.write(kOdomTopic, at(t + 0.001), o); });
  }
  for (std::size_t m = 0; m < kJoints; ++m) {
    const double t = 0.05 * m + 0.025;
    core::JointStateSample js;
    js.stamp = at(t);
    js.names = {"articulation"};
    js.positions = {0.05 * std::sin(0.4 * core::kPi * t)};
    js.velocities = {0.05 * 0.4 * core::kPi * std::cos(0.4 * core::kPi * t)};
    add(t + 0.001, [js, t](io::LogWriter& w) { w.write(kJointTopic, at(t + 0.001), js); });
  }
  for (std::size_t n = 0; n < kModes; ++n) {
    const double t = 0.5 * n + 0.01;
    const core::ModeSample mode{at(t), t < kLoadingFrom ? "navigating" : "loading"};
    add(t, [mode](io::LogWriter& w) { w.write(kModeTopic, mode.stamp, mode); });
  }

  std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    return a.receive != b.receive ? a.receive < b.receive : a.order < b.order;
  });
  io::LogWriter writer(path, compression);
  for (const auto& e : events) e.write(writer);
  writer.close();
}

}  // namespace adit::test
