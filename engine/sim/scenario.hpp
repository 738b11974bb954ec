#pragma once
// A simulation scenario: the world, the vehicle and its mission or flight, the sensors
// and what to write. Read from YAML (sample_logs/*.yaml); every key is checked (unknown
// keys, ranges, impossible geometry, routes through rock, unknown headings) before
// anything is simulated, and errors name the key and its line.

#include <string>

#include "engine/core/error.hpp"

#include "engine/sim/coal_roadway.hpp"
#include "engine/sim/drone_flight.hpp"
#include "engine/sim/imu_model.hpp"
#include "engine/sim/lhd_motion.hpp"
#include "engine/sim/lidar_model.hpp"
#include "engine/sim/room_and_pillar.hpp"
#include "engine/sim/wheel_odometry.hpp"

namespace adit::sim {

struct WorldSpec {
  std::string type = "room_and_pillar";  ///< room_and_pillar | coal_roadway
  int state = 0;                         ///< blasts applied before this drive (room_and_pillar)
  RoomAndPillarSpec room_and_pillar;
  CoalRoadwaySpec coal_roadway;
  template <class V>
  void visit(V& v) {
    v.field("type", type, {"", "kind of world", -1e300, 1e300, "room_and_pillar|coal_roadway"});
    v.field("state", state, {"", "number of the scenario's blasts applied", 0, 1000});
    visitGroup(v, "room_and_pillar", room_and_pillar, "room-and-pillar zone");
    visitGroup(v, "coal_roadway", coal_roadway, "coal roadway");
  }
};

struct VehicleSpec {
  std::string type = "lhd";  ///< lhd | drone
  LhdGeometry lhd;
  MissionSpec mission;
  DroneFlightSpec flight;
  template <class V>
  void visit(V& v) {
    v.field("type", type, {"", "kind of vehicle", -1e300, 1e300, "lhd|drone"});
    visitGroup(v, "lhd", lhd, "articulated loader geometry");
    visitGroup(v, "mission", mission, "LHD mission");
    visitGroup(v, "flight", flight, "drone flight");
  }
};

struct SensorsSpec {
  bool lidar_3d = true;  ///< false: no 3D LiDAR in the log at all (small, fast 2D localization logs; LHD only)
  Lidar3DSpec lidar;
  bool lasers_2d = true;  ///< the two horizontal 2D LiDARs (LHD only)
  Lidar2DSpec laser_front, laser_rear;
  ImuSpec imu;
  bool wheel_odometry = true;  ///< LHD only
  WheelOdometrySpec odometry;
  template <class V>
  void visit(V& v) {
    v.field("lidar_3d", lidar_3d, {"", "simulate the 3D LiDAR (false: no PointCloud2 topic, LHD only)"});
    visitGroup(v, "lidar", lidar, "3D LiDAR");
    v.field("lasers_2d", lasers_2d, {"", "simulate the two 2D LiDARs"});
    visitGroup(v, "laser_front", laser_front, "forward 2D LiDAR");
    visitGroup(v, "laser_rear", laser_rear, "backward 2D LiDAR");
    visitGroup(v, "imu", imu, "IMU");
    v.field("wheel_odometry", wheel_odometry, {"", "simulate wheel odometry"});
    visitGroup(v, "odometry", odometry, "wheel odometry");
  }
};

struct OutputSpec {
  std::string compression = "lz4";     ///< none | lz4 | bz2
  double start_time = 1700000000.0;    ///< [s] bag time of the first sample
  double truth_cloud_density = 40;     ///< [points/m^2] true world cloud
  double survey_density = 15;          ///< [points/m^2] survey (prior map) cloud
  double survey_noise = 0.02;          ///< [m] survey point noise
  double truth_map_resolution = 0.05;  ///< [m] true 2D map (LHD)
  double truth_map_band = 0.5;         ///< [m] the true map's walls: LiDAR height +- this
  double ground_truth_rate = 50;       ///< [Hz] ground-truth topics and TUM files
  template <class V>
  void visit(V& v) {
    v.field("compression", compression, {"", "bag chunk compression", -1e300, 1e300, "none|lz4|bz2"});
    v.field("start_time", start_time, {"s", "bag time of the first sample", 0, 4e9});
    v.field("truth_cloud_density", truth_cloud_density, {"1/m^2", "true cloud density", 0.1, 10000});
    v.field("survey_density", survey_density, {"1/m^2", "survey cloud density", 0.1, 10000});
    v.field("survey_noise", survey_noise, {"m", "survey noise (1 sigma)", 0, 1});
    v.field("truth_map_resolution", truth_map_resolution, {"m", "true 2D map resolution", 0.01, 1});
    v.field("truth_map_band", truth_map_band, {"m", "half height of the true map's band around the 2D LiDARs", 0, 2});
    v.field("ground_truth_rate", ground_truth_rate, {"Hz", "ground truth rate", 1, 1000});
  }
};

struct Scenario {
  std::string name;
  std::string description;
  int seed = 1;
  WorldSpec world;
  VehicleSpec vehicle;
  SensorsSpec sensors;
  OutputSpec output;

  std::string source;  ///< file it was read from (not a key)
  std::string text;    ///< its YAML text, copied into the manifest (not a key)

  template <class V>
  void visit(V& v) {
    v.field("name", name, {"", "scenario name"});
    v.field("description", description, {"", "what the scenario is for"});
    v.field("seed", seed, {"", "random seed", 0, 2147483647});
    visitGroup(v, "world", world, "the mine");
    visitGroup(v, "vehicle", vehicle, "the vehicle");
    visitGroup(v, "sensors", sensors, "the sensors");
    visitGroup(v, "output", output, "what to write");
  }
};

/// The defaults of a vehicle type: sensor setups and mounts like the papers' vehicles.
Scenario defaultScenario(const std::string& vehicleType);

/// Reads and fully validates a scenario (world geometry, headings, the route through free
/// space). Throws core::Error(path, "line N", "key '...': reason").
Scenario loadScenario(const std::string& path);
Scenario parseScenario(const std::string& yaml, const std::string& source);

/// Rethrows an error about a scenario key ("key 'world.blasts[1].heading'") with the
/// scenario file and the key's line.
[[noreturn]] void rethrowWithLine(const core::Error& e, const Scenario& s);

}  // namespace adit::sim
