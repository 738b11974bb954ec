#include "engine/sim/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <regex>
#include <sstream>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"

namespace adit::sim {
namespace {

// Line (1-based) of a dotted key path such as "world.blasts[2].heading", or 0.
int lineOfKey(const std::string& yaml, const std::string& path) {
  YAML::Node node;
  try {
    node = YAML::Load(yaml);
  } catch (const YAML::Exception&) {
    return 0;
  }
  int line = 0;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) {
    std::smatch m;
    std::string key = part;
    int index = -1;
    if (std::regex_match(part, m, std::regex(R"((\w+)\[(\d+)\])"))) {
      key = m[1];
      index = std::stoi(m[2]);
    }
    if (!node.IsMap()) return line;
    YAML::Node next;
    bool found = false;
    for (const auto& kv : node)
      if (kv.first.IsScalar() && kv.first.Scalar() == key) {  // a list or null key names no field
        line = kv.first.Mark().line + 1;
        next = kv.second;
        found = true;
      }
    if (!found) return line;
    node = next;
    if (index >= 0) {
      if (!node.IsSequence() || index >= static_cast<int>(node.size())) return line;
      node = node[static_cast<std::size_t>(index)];
      line = node.Mark().line + 1;
    }
  }
  return line;
}

}  // namespace

void rethrowWithLine(const core::Error& e, const Scenario& s) {
  std::smatch m;
  const std::string record = e.record();
  if (std::regex_search(record, m, std::regex(R"(key '([^']+)')"))) {
    if (const int line = lineOfKey(s.text, m[1]); line > 0)
      throw core::Error(s.source, "line " + std::to_string(line), record + ": " + e.reason());
  }
  throw core::Error(s.source, record, e.reason());
}

namespace {

std::string vehicleTypeOf(const std::string& yaml) {
  try {
    const YAML::Node n = YAML::Load(yaml);
    if (n.IsMap() && n["vehicle"] && n["vehicle"].IsMap() && n["vehicle"]["type"] && n["vehicle"]["type"].IsScalar())
      return n["vehicle"]["type"].as<std::string>();
  } catch (const YAML::Exception&) {
    // the full reader reports syntax errors with their line
  }
  return "lhd";
}

}  // namespace

Scenario defaultScenario(const std::string& vehicleType) {
  Scenario s;
  s.vehicle.type = vehicleType;
  SensorsSpec& sn = s.sensors;
  if (vehicleType == "drone") {
    s.world.type = "coal_roadway";
    // A 32-ring 360-degree LiDAR on top of the drone's body (its IMU frame).
    sn.lidar.rings = 32;
    sn.lidar.columns = 1024;
    sn.lidar.vfov_min_deg = -22.5;
    sn.lidar.vfov_max_deg = 22.5;
    sn.lidar.layout = "velodyne";
    sn.lidar.topic = "/lidar_points";
    sn.lidar.frame_id = "lidar";
    sn.lidar.mount = {0.05, 0, 0.12, 0, 0, 0};
    sn.imu.mount = {0, 0, 0, 0, 0, 0};
    sn.lasers_2d = false;
    sn.wheel_odometry = false;
  } else {
    // The paper's LHD: an OS2-32 "below horizon" on the front (bucket) body, tilted
    // slightly down; two LMS511-class 2D LiDARs on the rear body, 0.8 m above it.
    sn.lidar.mount = {-0.6, 0.0, 2.0, 0.0, 3.0, 0.0};
    sn.imu.mount = {-0.8, 0.0, 1.2, 0, 0, 0};
    sn.laser_front.topic = "/scan_front";
    sn.laser_front.frame_id = "laser_front";
    sn.laser_front.mount = {0.6, 0.0, 2.8, 0, 0, 0};
    sn.laser_rear.topic = "/scan_rear";
    sn.laser_rear.frame_id = "laser_rear";
    sn.laser_rear.mount = {-0.6, 0.0, 2.8, 0, 0, 180};
  }
  return s;
}

namespace {

// A leg's occluded sector must lie inside the front 2D LiDAR's view, and its range
// inside what the laser can measure.
void checkOcclusions(const Scenario& s) {
  const Lidar2DSpec& laser = s.sensors.laser_front;
  const auto& legs = s.vehicle.mission.legs;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const std::string key = "vehicle.mission.legs[" + std::to_string(i) + "]";
    const auto fail = [&](const std::string& field, const std::string& reason) {
      const std::string k = key + "." + field;
      throw core::Error(s.source, "line " + std::to_string(lineOfKey(s.text, k)), "key '" + k + "': " + reason);
    };
    const std::vector<double>& o = legs[i].occlude_front;
    if (o.empty()) continue;
    if (o.size() != 2) fail("occlude_front", "expected [from_deg, to_deg]");
    if (!(o[0] < o[1])) fail("occlude_front", "from_deg must be below to_deg");
    const double half = 0.5 * laser.fov_deg;
    if (o[0] < -half || o[1] > half) {
      std::ostringstream view;
      view << "the sector leaves the front 2D LiDAR's view [" << -half << ", " << half << "] deg";
      fail("occlude_front", view.str());
    }
    if (!s.sensors.lasers_2d) fail("occlude_front", "there is no front 2D LiDAR to hide (lasers_2d is false)");
    if (legs[i].occluder_range < laser.min_range || legs[i].occluder_range > laser.max_range)
      fail("occluder_range", "outside the front 2D LiDAR's range [min_range, max_range]");
  }
}

}  // namespace

Scenario parseScenario(const std::string& yaml, const std::string& source) {
  const std::string type = vehicleTypeOf(yaml);
  Scenario s = defaultScenario(type == "drone" ? "drone" : "lhd");
  core::YamlReader::fromString(yaml, source).load(s);
  s.source = source;
  s.text = yaml;
  if (s.name.empty()) throw core::Error(source, "", "key 'name' is required");
  const auto checkMount = [&](const std::vector<double>& m, const std::string& key) {
    if (m.size() != 6)
      throw core::Error(source, "line " + std::to_string(lineOfKey(yaml, key)),
                        "key '" + key + "': expected 6 numbers x y z roll pitch yaw");
  };
  checkMount(s.sensors.lidar.mount, "sensors.lidar.mount");
  checkMount(s.sensors.imu.mount, "sensors.imu.mount");
  checkMount(s.sensors.laser_front.mount, "sensors.laser_front.mount");
  checkMount(s.sensors.laser_rear.mount, "sensors.laser_rear.mount");
  if (s.vehicle.type == "drone" && s.world.type != "coal_roadway")
    throw core::Error(source, "line " + std::to_string(lineOfKey(yaml, "world.type")),
                      "key 'world.type': the drone flies in a coal_roadway world");
  if (s.vehicle.type == "lhd" && s.world.type != "room_and_pillar")
    throw core::Error(source, "line " + std::to_string(lineOfKey(yaml, "world.type")),
                      "key 'world.type': the LHD drives in a room_and_pillar world");
  if (s.vehicle.type == "drone" && !s.sensors.lidar_3d)
    throw core::Error(source, "line " + std::to_string(lineOfKey(yaml, "sensors.lidar_3d")),
                      "key 'sensors.lidar_3d': the drone's 3D LiDAR is its only range sensor");
  checkOcclusions(s);
  return s;
}

Scenario loadScenario(const std::string& path) { return parseScenario(core::readFile(path), path); }

}  // namespace adit::sim
