#include "engine/review/edits.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/core/error.hpp"
#include "engine/core/json_text.hpp"

namespace adit::review {
namespace {

using nlohmann::json;
constexpr std::int8_t kFree = 0, kOccupied = 100;

std::vector<Eigen::Vector2d> points(const json& a, const std::string& file, const std::string& where) {
  if (!a.is_array()) throw core::Error(file, where, "expected a list of [x, y] points");
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const json& p = a[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() ||
        !std::isfinite(p[0].get<double>()) || !std::isfinite(p[1].get<double>()))
      throw core::Error(file, where + "[" + std::to_string(i) + "]", "expected [x, y] in metres");
    out.emplace_back(p[0].get<double>(), p[1].get<double>());
  }
  return out;
}

std::vector<cv::Point> cellsOf(const std::vector<Eigen::Vector2d>& pts, const core::GridMap& map) {
  std::vector<cv::Point> out;
  for (const Eigen::Vector2d& v : pts)
    out.emplace_back(static_cast<int>(std::floor((v.x() - map.origin.x) / map.resolution)),
                     static_cast<int>(std::floor((v.y() - map.origin.y) / map.resolution)));
  return out;
}

}  // namespace

std::vector<MapEdit> readEdits(const std::string& text, const std::string& file) {
  json j = core::parseJsonText(text, file);
  if (!j.is_object() || !j.contains("edits") || !j["edits"].is_array())
    throw core::Error(file, "key 'edits'", "expected a list of edits");
  std::vector<MapEdit> out;
  for (std::size_t i = 0; i < j["edits"].size(); ++i) {
    const json& e = j["edits"][i];
    const std::string where = "edits[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("op") || !e["op"].is_string())
      throw core::Error(file, where, "expected an object with an 'op'");
    MapEdit m;
    m.op = e["op"].get<std::string>();
    const bool area = m.op == "erase" || m.op == "fill_unknown";
    if (area && e.contains("polygon")) {
      if (e.contains("polyline")) throw core::Error(file, where, "give a polygon or a brushed polyline, not both");
      m.points = points(e["polygon"], file, where + ".polygon");
      if (m.points.size() < 3) throw core::Error(file, where + ".polygon", "a polygon needs at least 3 points");
    } else if (area || m.op == "wall") {
      m.stroke = area;
      m.points = points(e.value("polyline", json()), file, where + ".polyline");
      const std::size_t least = area ? 1 : 2;
      if (m.points.size() < least)
        throw core::Error(
            file, where + ".polyline",
            area ? "expected a polygon, or a brushed polyline of at least 1 point" : "a wall needs at least 2 points");
      const json& w = e.value("width", json(0.2));
      m.width = w.is_number() ? w.get<double>() : -1;
      if (!(m.width > 0 && m.width < 10)) throw core::Error(file, where + ".width", "expected 0 < width < 10 m");
    } else {
      throw core::Error(file, where + ".op", "'" + m.op + "' is not an edit (erase, wall or fill_unknown)");
    }
    if (m.op == "fill_unknown") {
      m.value = e.value("value", "");
      if (m.value != "free" && m.value != "occupied")
        throw core::Error(file, where + ".value", "expected free or occupied");
    }
    if (e.contains("fixes")) {
      if (!e["fixes"].is_array()) throw core::Error(file, where + ".fixes", "expected a list of finding ids");
      for (const json& f : e["fixes"]) {
        if (!f.is_string()) throw core::Error(file, where + ".fixes", "expected a list of finding ids");
        m.fixes.push_back(f.get<std::string>());
      }
    }
    m.note = e.value("note", "");
    out.push_back(std::move(m));
  }
  return out;
}

std::string editsJson(const std::vector<MapEdit>& edits) {
  json a = json::array();
  for (const MapEdit& m : edits) {
    json pts = json::array();
    for (const Eigen::Vector2d& p : m.points) pts.push_back({p.x(), p.y()});
    const bool line = m.op == "wall" || m.stroke;
    json e = {{"op", m.op}, {line ? "polyline" : "polygon", pts}, {"fixes", m.fixes}, {"note", m.note}};
    if (line) e["width"] = m.width;
    if (m.op == "fill_unknown") e["value"] = m.value;
    a.push_back(e);
  }
  return json{{"edits", a}}.dump();
}

core::GridMap applyEdits(const core::GridMap& map, const std::vector<MapEdit>& edits,
                         std::vector<std::size_t>* changed) {
  core::GridMap out = map;
  if (changed) changed->clear();
  for (const MapEdit& e : edits) {
    cv::Mat mask = cv::Mat::zeros(map.height, map.width, CV_8U);
    const std::vector<cv::Point> pts = cellsOf(e.points, map);
    if (e.op == "wall" || e.stroke) {
      const int thickness = std::max(1, static_cast<int>(std::lround(e.width / map.resolution)));
      if (pts.size() == 1)  // a brush dab
        cv::circle(mask, pts[0], std::max(0, thickness / 2), 255, cv::FILLED, cv::LINE_8);
      else
        cv::polylines(mask, std::vector<std::vector<cv::Point>>{pts}, false, 255, thickness, cv::LINE_8);
    } else {
      cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{pts}, 255);
    }
    const std::int8_t value = e.op == "erase"     ? kFree
                              : e.op == "wall"    ? kOccupied
                              : e.value == "free" ? kFree
                                                  : kOccupied;
    std::size_t n = 0;
    for (int y = 0; y < map.height; ++y)
      for (int x = 0; x < map.width; ++x) {
        if (!mask.at<std::uint8_t>(y, x)) continue;
        std::int8_t& c = out.at(x, y);
        if (e.op == "fill_unknown" && c != core::GridMap::kUnknown) continue;
        if (c != value) ++n;
        c = value;
      }
    if (changed) changed->push_back(n);
  }
  return out;
}

}  // namespace adit::review
