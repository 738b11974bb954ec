#pragma once
// The layers a vehicle gets with its map (stored in the project per map id, like nav2's and
// VDA 5050's zones): keepout zones, speed zones (a percentage of the vehicle's speed, or an
// absolute limit in m/s) and named target poses (dump point, draw points, parking).
//
// ZONES.json: { "zones": [ { "id": "K1", "type": "keepout", "name": "...", "polygon": [[x, y], ...] },
//   { "id": "S1", "type": "speed", "percent": 40, "polygon": [...] },
//   { "id": "S2", "type": "speed", "speed_mps": 1.5, "polygon": [...] } ],
//   "targets": [ { "name": "dump 1", "kind": "dump", "x": 0, "y": 0, "yaw_deg": 90 } ] }   [m]

#include <string>
#include <vector>

#include <Eigen/Core>

namespace adit::bundle {

struct Zone {
  std::string id;
  std::string type;  ///< keepout | speed
  std::string name;
  std::vector<Eigen::Vector2d> polygon;  ///< [m] map frame, at least 3 points
  double percent = 0;                    ///< speed: the limit in % of the vehicle's speed (1..100), or 0
  double speed_mps = 0;                  ///< speed: an absolute limit [m/s], or 0
};

struct TargetPose {
  std::string name;
  std::string kind;              ///< dump | draw | parking | other
  double x = 0, y = 0, yaw = 0;  ///< [m], [rad]
};

struct ZoneSet {
  std::vector<Zone> zones;
  std::vector<TargetPose> targets;
  bool empty() const { return zones.empty() && targets.empty(); }
};

/// Throws core::Error naming `file` and the entry ("zones[1].percent") for anything wrong:
/// an unknown type, a polygon under 3 points, a speed zone with neither or both limits, a
/// limit out of range, two zones with one id, a target without a name.
ZoneSet readZoneSet(const std::string& json, const std::string& file);
/// The set as a JSON object's text (the format above).
std::string zoneSetJson(const ZoneSet& z);
/// The target poses as YAML (name, kind, x, y, yaw in degrees), for the vehicle.
std::string targetsYaml(const ZoneSet& z);

}  // namespace adit::bundle
