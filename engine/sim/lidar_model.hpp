#pragma once
// LiDAR sensor models. A scan is taken from the moving sensor: every firing has its own
// time and casts from the sensor pose at that time, so the points carry real motion
// distortion and their time offsets say exactly when each was measured (what deskewing
// needs). Points are returned in the sensor frame, as a driver publishes them.
//
// Patterns: "spinning" (rings x columns per revolution, like Ouster / Velodyne / Hesai)
// and "rosette" (a non-repetitive two-prism pattern like Livox, forward looking).

#include <string>
#include <vector>

#include "engine/core/sensor_data.hpp"
#include "engine/sim/motion_track.hpp"
#include "engine/sim/ray_caster.hpp"

namespace adit::sim {

struct Lidar3DSpec {
  std::string pattern = "spinning";  ///< spinning | rosette
  int rings = 32;
  int columns = 1024;
  double vfov_min_deg = -22.5, vfov_max_deg = 0.0;  ///< spinning: elevation of the lowest / highest ring
  double rosette_fov_deg = 70.4;                    ///< rosette: full cone angle
  double rosette_points_per_second = 100000;
  double rate_hz = 10;
  double min_range = 0.5, max_range = 120;  ///< [m]
  double range_noise = 0.02;                ///< [m] standard deviation
  double dropout = 0.003;                   ///< probability that a return is lost
  std::string layout = "ouster";            ///< PointCloud2 fields: ouster | velodyne | timestamp
  std::string topic = "/os_cloud_node/points";
  std::string frame_id = "os_sensor";
  std::vector<double> mount = {0, 0, 0, 0, 0, 0};  ///< x y z [m] roll pitch yaw [deg] in the body frame

  template <class V>
  void visit(V& v) {
    v.field("pattern", pattern, {"", "scan pattern", -1e300, 1e300, "spinning|rosette"});
    v.field("rings", rings, {"", "lasers (spinning)", 1, 256});
    v.field("columns", columns, {"", "firings per revolution (spinning)", 16, 8192});
    v.field("vfov_min_deg", vfov_min_deg, {"deg", "lowest ring elevation", -90, 90});
    v.field("vfov_max_deg", vfov_max_deg, {"deg", "highest ring elevation", -90, 90});
    v.field("rosette_fov_deg", rosette_fov_deg, {"deg", "rosette cone angle", 5, 170});
    v.field("rosette_points_per_second", rosette_points_per_second, {"1/s", "rosette point rate", 1000, 2e6});
    v.field("rate_hz", rate_hz, {"Hz", "scan rate", 1, 50});
    v.field("min_range", min_range, {"m", "closest return", 0, 10});
    v.field("max_range", max_range, {"m", "farthest return", 1, 1000});
    v.field("range_noise", range_noise, {"m", "range noise (1 sigma)", 0, 1});
    v.field("dropout", dropout, {"", "share of lost returns", 0, 1});
    v.field("layout", layout, {"", "PointCloud2 field layout", -1e300, 1e300, "ouster|velodyne|timestamp"});
    v.field("topic", topic, {"", "ROS topic"});
    v.field("frame_id", frame_id, {"", "sensor frame"});
    v.field("mount", mount, {"m, deg", "x y z roll pitch yaw in the body frame"});
  }
};

struct Lidar2DSpec {
  double fov_deg = 190;
  double step_deg = 0.25;
  double rate_hz = 25;
  double min_range = 0.5, max_range = 80;  ///< [m]
  double range_noise = 0.012;              ///< [m]
  double dropout = 0.002;
  std::string topic = "/scan_front";
  std::string frame_id = "laser_front";
  std::vector<double> mount = {0, 0, 0, 0, 0, 0};  ///< x y z [m] roll pitch yaw [deg] in the body frame

  template <class V>
  void visit(V& v) {
    v.field("fov_deg", fov_deg, {"deg", "field of view", 10, 360});
    v.field("step_deg", step_deg, {"deg", "angular step", 0.05, 5});
    v.field("rate_hz", rate_hz, {"Hz", "scan rate", 1, 100});
    v.field("min_range", min_range, {"m", "closest return", 0, 10});
    v.field("max_range", max_range, {"m", "farthest return", 1, 500});
    v.field("range_noise", range_noise, {"m", "range noise (1 sigma)", 0, 1});
    v.field("dropout", dropout, {"", "share of lost returns", 0, 1});
    v.field("topic", topic, {"", "ROS topic"});
    v.field("frame_id", frame_id, {"", "sensor frame"});
    v.field("mount", mount, {"m, deg", "x y z roll pitch yaw in the body frame"});
  }
};

/// x y z roll pitch yaw (degrees) -> pose.
core::Pose3 mountPose(const std::vector<double>& mount);

class LidarSimulator {
 public:
  /// `track` is the motion of the body the sensor is mounted on.
  LidarSimulator(const Lidar3DSpec& spec, const RayCaster& rays, std::uint64_t seed);
  /// Simulates the scan that starts at `start`; the body track must cover the sweep.
  core::LidarScan scan(const MotionTrack& body, core::Stamp start, std::uint64_t scanIndex) const;
  double sweepTime() const { return 1.0 / spec_.rate_hz; }

 private:
  Lidar3DSpec spec_;
  const RayCaster& rays_;
  std::uint64_t seed_;
  core::Pose3 mount_;
  std::vector<Eigen::Vector3f> directions_;  // per firing slot, sensor frame
  std::vector<float> offsets_;               // per firing slot [s]
  std::vector<std::uint16_t> rings_;
};

/// Something on the vehicle that hides a sector of a 2D LiDAR for a while (the full bucket
/// in front of the front laser while loading): beams inside the sector measure its range
/// (with the sensor's noise) instead of the world.
struct SectorOccluder {
  core::Stamp from, to;         ///< while a beam's time is in [from, to)
  double angle_min, angle_max;  ///< [rad] in the sensor frame
  double range;                 ///< [m]
};

class Laser2DSimulator {
 public:
  Laser2DSimulator(const Lidar2DSpec& spec, const RayCaster& rays, std::uint64_t seed,
                   std::vector<SectorOccluder> occluders = {});
  /// The scan's first beam is measured at `start`; beams follow at time_increment.
  core::LaserScan2D scan(const MotionTrack& body, core::Stamp start, std::uint64_t scanIndex) const;
  double period() const { return 1.0 / spec_.rate_hz; }

 private:
  Lidar2DSpec spec_;
  const RayCaster& rays_;
  std::uint64_t seed_;
  core::Pose3 mount_;
  int beams_;
  std::vector<SectorOccluder> occluders_;
};

}  // namespace adit::sim
