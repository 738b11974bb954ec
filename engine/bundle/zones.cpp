#include "engine/bundle/zones.hpp"

#include <fmt/format.h>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "engine/core/angles.hpp"
#include "engine/core/error.hpp"
#include "engine/core/json_text.hpp"

namespace adit::bundle {
namespace {

using nlohmann::json;

double number(const json& o, const char* key, const std::string& file, const std::string& where, double fallback) {
  if (!o.contains(key)) return fallback;
  if (!o[key].is_number() || !std::isfinite(o[key].get<double>()))
    throw core::Error(file, where + "." + key, "expected a number");
  return o[key].get<double>();
}

std::string textOf(const json& o, const char* key, const std::string& file, const std::string& where) {
  if (!o.contains(key)) return "";
  if (!o[key].is_string()) throw core::Error(file, where + "." + key, "expected text");
  return o[key].get<std::string>();
}

}  // namespace

ZoneSet readZoneSet(const std::string& text, const std::string& file) {
  json j = core::parseJsonText(text, file);
  if (!j.is_object()) throw core::Error(file, "", "expected an object with 'zones' and 'targets'");
  ZoneSet z;
  std::set<std::string> ids;
  const json zones = j.value("zones", json::array()), targets = j.value("targets", json::array());
  if (!zones.is_array()) throw core::Error(file, "zones", "expected a list");
  if (!targets.is_array()) throw core::Error(file, "targets", "expected a list");
  for (std::size_t i = 0; i < zones.size(); ++i) {
    const std::string where = "zones[" + std::to_string(i) + "]";
    const json& o = zones[i];
    if (!o.is_object()) throw core::Error(file, where, "expected an object");
    Zone zone;
    zone.id = textOf(o, "id", file, where);
    zone.type = textOf(o, "type", file, where);
    zone.name = textOf(o, "name", file, where);
    if (zone.id.empty()) zone.id = fmt::format("Z{}", i + 1);
    if (!ids.insert(zone.id).second) throw core::Error(file, where + ".id", "'" + zone.id + "' is used twice");
    if (zone.type != "keepout" && zone.type != "speed")
      throw core::Error(file, where + ".type", "'" + zone.type + "' is not a zone type (keepout or speed)");
    if (!o.contains("polygon") || !o["polygon"].is_array())
      throw core::Error(file, where + ".polygon", "expected a list of [x, y]");
    for (const json& p : o["polygon"]) {
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
        throw core::Error(file, where + ".polygon", "expected [x, y] points in metres");
      zone.polygon.emplace_back(p[0].get<double>(), p[1].get<double>());
    }
    if (zone.polygon.size() < 3) throw core::Error(file, where + ".polygon", "a zone needs at least 3 points");
    if (zone.type == "speed") {
      zone.percent = number(o, "percent", file, where, 0);
      zone.speed_mps = number(o, "speed_mps", file, where, 0);
      if ((zone.percent > 0) == (zone.speed_mps > 0))
        throw core::Error(file, where, "a speed zone needs either 'percent' or 'speed_mps'");
      if (zone.percent > 0 && !(zone.percent >= 1 && zone.percent <= 100))
        throw core::Error(file, where + ".percent", "expected 1 to 100");
      if (zone.speed_mps > 0 && !(zone.speed_mps <= 10))
        throw core::Error(file, where + ".speed_mps", "expected above 0 and up to 10 m/s");
    }
    z.zones.push_back(std::move(zone));
  }
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const std::string where = "targets[" + std::to_string(i) + "]";
    const json& o = targets[i];
    if (!o.is_object()) throw core::Error(file, where, "expected an object");
    TargetPose t;
    t.name = textOf(o, "name", file, where);
    t.kind = textOf(o, "kind", file, where);
    if (t.name.empty()) throw core::Error(file, where + ".name", "a target pose needs a name");
    if (t.kind.empty()) t.kind = "other";
    t.x = number(o, "x", file, where, NAN), t.y = number(o, "y", file, where, NAN);
    if (!std::isfinite(t.x) || !std::isfinite(t.y)) throw core::Error(file, where, "a target pose needs x and y");
    t.yaw = core::deg2rad(number(o, "yaw_deg", file, where, 0));
    z.targets.push_back(std::move(t));
  }
  return z;
}

std::string zoneSetJson(const ZoneSet& z) {
  json zones = json::array(), targets = json::array();
  for (const Zone& zone : z.zones) {
    json poly = json::array();
    for (const Eigen::Vector2d& p : zone.polygon) poly.push_back({p.x(), p.y()});
    json o = {{"id", zone.id}, {"type", zone.type}, {"name", zone.name}, {"polygon", poly}};
    if (zone.percent > 0) o["percent"] = zone.percent;
    if (zone.speed_mps > 0) o["speed_mps"] = zone.speed_mps;
    zones.push_back(o);
  }
  for (const TargetPose& t : z.targets)
    targets.push_back({{"name", t.name}, {"kind", t.kind}, {"x", t.x}, {"y", t.y}, {"yaw_deg", core::rad2deg(t.yaw)}});
  return json{{"zones", zones}, {"targets", targets}}.dump();
}

// A double-quoted YAML scalar.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

std::string targetsYaml(const ZoneSet& z) {
  std::string out = "# Target poses in the map frame: x, y [m], yaw [deg]\ntargets:\n";
  if (z.targets.empty()) return out + "  []\n";
  for (const TargetPose& t : z.targets)
    out += fmt::format("  - {{name: {}, kind: {}, x: {}, y: {}, yaw_deg: {}}}\n", quoted(t.name), quoted(t.kind), t.x,
                       t.y, core::rad2deg(t.yaw));
  return out;
}

}  // namespace adit::bundle
