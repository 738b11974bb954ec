#include "engine/eval/marker_file.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"

namespace adit::eval {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::vector<Marker> fromJson(const std::string& path, const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // syntax, or a number no double holds
    throw core::Error(path, "", std::string("is not valid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("markers") || j["markers"].is_null())
    throw core::Error(path, "", "has no markers (no \"markers\" array; the world of this run has none)");
  const auto& arr = j["markers"];
  if (!arr.is_array()) throw core::Error(path, "markers", "is not an array");
  std::vector<Marker> out;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const std::string rec = "markers[" + std::to_string(i) + "]";
    const auto& m = arr[i];
    if (!m.is_object() || !m.contains("id") || !m["id"].is_string())
      throw core::Error(path, rec, "has no string \"id\"");
    if (!m.contains("distance_m") || !m["distance_m"].is_number())
      throw core::Error(path, rec, "has no number \"distance_m\"");
    const auto& p = m.contains("position") ? m["position"] : nlohmann::json();
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
      throw core::Error(path, rec, "has no \"position\" of three numbers");
    out.push_back({m["id"].get<std::string>(), m["distance_m"].get<double>(),
                   Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>())});
  }
  return out;
}

std::vector<Marker> fromCsv(const std::string& path, const std::string& text) {
  std::vector<Marker> out;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cols;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cols.push_back(trim(c));
    const std::string rec = "line " + std::to_string(n);
    if (cols.size() != 5)
      throw core::Error(path, rec,
                        "has " + std::to_string(cols.size()) + " columns, expected 5 (id, distance_m, x, y, z)");
    double v[4];
    bool numeric = true;
    for (int k = 0; k < 4 && numeric; ++k) {
      std::size_t used = 0;
      try {
        v[k] = std::stod(cols[static_cast<std::size_t>(k + 1)], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      numeric = used == cols[static_cast<std::size_t>(k + 1)].size() && used > 0 && std::isfinite(v[k]);
    }
    if (!numeric) {
      if (out.empty() && cols[0] == "id") continue;  // header line
      throw core::Error(path, rec, "distance_m, x, y and z must be finite numbers");
    }
    if (cols[0].empty()) throw core::Error(path, rec, "has an empty marker id");
    out.push_back({cols[0], v[0], Eigen::Vector3d(v[1], v[2], v[3])});
  }
  return out;
}

}  // namespace

std::vector<Marker> readMarkers(const std::string& path) {
  const std::string text = core::readFile(path);
  const std::string start = trim(text.substr(0, 64));
  const bool json =
      (path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0) || (!start.empty() && start[0] == '{');
  std::vector<Marker> out = json ? fromJson(path, text) : fromCsv(path, text);
  if (out.empty()) throw core::Error(path, "", "has no markers");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!std::isfinite(out[i].distance_m) || !out[i].position.allFinite())
      throw core::Error(path, out[i].id, "has a non-finite distance or position");
    if (!ids.insert(out[i].id).second) throw core::Error(path, out[i].id, "appears twice");
  }
  return out;
}

}  // namespace adit::eval
