#include "engine/io/grid_map_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <ostream>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/io/map_image.hpp"
#include "engine/io/pgm.hpp"
#include "engine/io/text_lines.hpp"

namespace adit::io {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxSide = 32767;

std::string keyRecord(const char* key) { return std::string("key '") + key + "'"; }
std::string num(double v) { return text::formatDouble(v); }

// ---- YAML -> MapMetadata (nav2's loadMapYaml, plus the checks nav2 leaves out) ----------

class MapYaml {
 public:
  MapYaml(const std::string& path, const YAML::Node& doc) : path_(path), doc_(doc) {}

  YAML::Node required(const char* key) const {
    const YAML::Node n = doc_[key];
    if (!n.IsDefined()) throw core::Error(path_, keyRecord(key), "required tag is missing");
    if (n.IsNull()) throw core::Error(path_, keyRecord(key), "has no value");
    return n;
  }

  double number(const char* key, const YAML::Node& n) const {
    if (n.IsScalar()) {
      if (auto v = text::parseDouble(n.Scalar())) return *v;
      try {
        return n.as<double>();  // YAML spellings: .inf, .nan
      } catch (const YAML::Exception&) {
      }
      throw core::Error(path_, keyRecord(key), "expected a number, got '" + n.Scalar() + "'");
    }
    throw core::Error(path_, keyRecord(key), "expected a number");
  }
  double number(const char* key) const { return number(key, required(key)); }

  double threshold(const char* key) const {
    const double v = number(key);
    if (!(v >= 0.0 && v <= 1.0)) throw core::Error(path_, keyRecord(key), "must be within [0, 1], got " + num(v));
    return v;
  }

  bool negate() const {
    const YAML::Node n = required("negate");
    if (n.IsScalar()) {
      if (auto v = text::parseDouble(n.Scalar()); v && *v == std::floor(*v)) return *v != 0;  // nav2: as<int>
      try {
        return n.as<bool>();  // nav2: then as<bool>
      } catch (const YAML::Exception&) {
      }
    }
    throw core::Error(path_, keyRecord("negate"), "expected 0, 1, true or false, got '" + n.Scalar() + "'");
  }

  MapMode mode() const {
    const YAML::Node n = doc_["mode"];
    if (!n.IsDefined() || n.IsNull()) return MapMode::Trinary;
    std::string s = n.IsScalar() ? n.Scalar() : "";
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    if (s == "trinary") return MapMode::Trinary;
    if (s == "scale") return MapMode::Scale;
    if (s == "raw") return MapMode::Raw;
    throw core::Error(
        path_, keyRecord("mode"),
        "unknown mode '" + (n.IsScalar() ? n.Scalar() : std::string("?")) + "' (expected trinary, scale or raw)");
  }

 private:
  const std::string& path_;
  const YAML::Node& doc_;
};

MapMetadata parseMetadata(const std::string& path) {
  const std::string text = core::readFile(path);
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw core::Error(path, "line " + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
  if (!doc.IsMap()) throw core::Error(path, "", "expected a YAML mapping of key: value (a map_server map file)");
  const MapYaml y(path, doc);

  MapMetadata m;
  const YAML::Node image = y.required("image");
  m.image = image.IsScalar() ? image.Scalar() : "";
  if (m.image.empty()) throw core::Error(path, keyRecord("image"), "is empty (expected the image file's name)");

  m.resolution = y.number("resolution");
  if (!std::isfinite(m.resolution) || m.resolution <= 0)
    throw core::Error(path, keyRecord("resolution"),
                      "must be a positive number of metres per cell, got " + num(m.resolution));

  const YAML::Node origin = y.required("origin");
  if (!origin.IsSequence()) throw core::Error(path, keyRecord("origin"), "expected a list [x, y, yaw]");
  if (origin.size() != 3)
    throw core::Error(path, keyRecord("origin"),
                      "expected 3 elements [x, y, yaw], found " + std::to_string(origin.size()));
  double o[3];
  for (std::size_t i = 0; i < 3; ++i) {
    o[i] = y.number("origin", origin[i]);
    if (!std::isfinite(o[i])) throw core::Error(path, keyRecord("origin"), "element " + num(o[i]) + " is not finite");
  }
  m.origin = core::Pose2(o[0], o[1], o[2]);

  m.free_thresh = y.threshold("free_thresh");
  m.occupied_thresh = y.threshold("occupied_thresh");
  m.mode = y.mode();
  m.negate = y.negate();
  if (const YAML::Node b = doc["adit_beam_placement"]; b.IsDefined() && !b.IsNull()) {
    m.beam_placement = b.IsScalar() ? b.Scalar() : "?";
    if (m.beam_placement != "flat" && m.beam_placement != "tilted")
      throw core::Error(path, keyRecord("adit_beam_placement"),
                        "expected flat or tilted, got '" + m.beam_placement + "'");
  }
  if (!(m.free_thresh < m.occupied_thresh))
    throw core::Error(path, keyRecord("free_thresh"),
                      "free_thresh " + num(m.free_thresh) + " must be below occupied_thresh " + num(m.occupied_thresh));
  return m;
}

// ---- pixels <-> cells (nav2's loadMapFromFile) ---------------------------------------

std::int8_t cellOf(double shade, double alpha, bool hasAlpha, const MapMetadata& m) {
  if (m.mode == MapMode::Raw) {
    const double v = std::round(shade * 255);
    return v <= 100 ? static_cast<std::int8_t>(v) : core::GridMap::kUnknown;
  }
  if (m.mode == MapMode::Scale && alpha < 1.0) return core::GridMap::kUnknown;
  if (m.mode == MapMode::Trinary && hasAlpha) shade = (3 * shade + alpha) / 4;  // alpha as a 4th channel
  const double p = m.negate ? shade : 1.0 - shade;
  if (m.occupied_thresh < p) return 100;
  if (p < m.free_thresh) return 0;
  if (m.mode == MapMode::Trinary) return core::GridMap::kUnknown;
  return static_cast<std::int8_t>(std::rint((p - m.free_thresh) / (m.occupied_thresh - m.free_thresh) * 100.0));
}

// what: "the image" or "the map"; unit: "pixels" or "cells".
void checkSize(const std::string& path, int width, int height, const char* what, const char* unit) {
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    throw core::Error(path, "",
                      std::string(what) + " is " + std::to_string(width) + " x " + std::to_string(height) + " " + unit +
                          "; a map must have 1 to 32767 cells per side");
}

std::string yamlString(const std::string& s) {
  const bool plain = !s.empty() && std::isalnum(static_cast<unsigned char>(s[0])) &&
                     std::all_of(s.begin(), s.end(), [](unsigned char c) {
                       return std::isalnum(c) || c == '.' || c == '_' || c == '-' || c == '+';
                     });
  if (plain) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

// Thresholds that make nav2 reload the trinary pixels 0 / 205 / 254 as 100 / -1 / 0.
MapMetadata trinaryYamlThresholds(const MapWriteOptions& opt) {
  constexpr double kUnknownP = 50.0 / 255.0, kFreeP = 1.0 / 255.0, kMargin = 1e-4;
  MapMetadata m;
  m.occupied_thresh =
      opt.occupied_thresh > kUnknownP + kMargin && opt.occupied_thresh < 1 - kMargin ? opt.occupied_thresh : 0.65;
  m.free_thresh = opt.free_thresh > kFreeP + kMargin && opt.free_thresh < kUnknownP - kMargin ? opt.free_thresh : 0.196;
  return m;
}

// For each cell value 0..100 the 8-bit gray level nav2's scale loader maps closest to it.
std::vector<std::uint8_t> scaleLevels(const MapMetadata& m) {
  std::vector<int> best(101, -1);
  for (int v = 255; v >= 0; --v) {
    const int c = cellOf(v / 255.0, 1.0, false, m);
    for (int target = 0; target <= 100; ++target)
      if (best[target] < 0 || std::abs(c - target) < std::abs(cellOf(best[target] / 255.0, 1.0, false, m) - target))
        best[target] = v;
  }
  return std::vector<std::uint8_t>(best.begin(), best.end());
}

}  // namespace

const char* toString(MapMode m) {
  switch (m) {
    case MapMode::Trinary: return "trinary";
    case MapMode::Scale: return "scale";
    case MapMode::Raw: return "raw";
  }
  return "?";
}

LoadedMap readGridMap(const std::string& yamlPath) {
  LoadedMap out;
  out.meta = parseMetadata(yamlPath);
  const fs::path image(out.meta.image);
  out.image_path = image.is_absolute() ? image.string() : (fs::path(yamlPath).parent_path() / image).string();
  std::error_code ec;
  if (!fs::is_regular_file(out.image_path, ec))
    throw core::Error(out.image_path, "", "no such image file (named by 'image' in " + yamlPath + ")");

  const MapPixels px = loadMapPixels(out.image_path);
  checkSize(out.image_path, px.width, px.height, "the image", "pixels");
  core::GridMap& g = out.map;
  g = core::GridMap(px.width, px.height, out.meta.resolution, out.meta.origin);
  g.beam_placement = out.meta.beam_placement;
  for (int y = 0; y < px.height; ++y)
    for (int x = 0; x < px.width; ++x)
      g.at(x, px.height - 1 - y) = cellOf(px.shade(x, y), px.alpha(x, y), px.hasAlpha(), out.meta);
  return out;
}

void writeGridMap(const std::string& yamlPath, const core::GridMap& map, const MapWriteOptions& opt) {
  const fs::path yp(yamlPath);
  std::string ext = yp.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".yaml" && ext != ".yml")
    throw core::Error(yamlPath, "", "a map file name must end in .yaml (the image goes next to it)");
  std::error_code ec;
  if (!yp.parent_path().empty() && !fs::is_directory(yp.parent_path(), ec))
    throw core::Error(yamlPath, "", "the folder does not exist");
  checkSize(yamlPath, map.width, map.height, "the map", "cells");
  if (map.cells.size() != static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height))
    throw core::Error(yamlPath, "", "the map has " + std::to_string(map.cells.size()) + " cells, not width * height");
  if (!std::isfinite(map.resolution) || map.resolution <= 0)
    throw core::Error(yamlPath, "", "the map's resolution must be positive, got " + num(map.resolution));
  if (!std::isfinite(map.origin.x) || !std::isfinite(map.origin.y))
    throw core::Error(yamlPath, "", "the map's origin is not finite");
  if (!map.beam_placement.empty() && map.beam_placement != "flat" && map.beam_placement != "tilted")
    throw core::Error(yamlPath, "",
                      "the map's beam placement must be flat or tilted, got '" + map.beam_placement + "'");
  if (!(opt.free_thresh >= 0 && opt.free_thresh < opt.occupied_thresh && opt.occupied_thresh <= 1))
    throw core::Error(yamlPath, "",
                      "thresholds must satisfy 0 <= free_thresh < occupied_thresh <= 1, got free " +
                          num(opt.free_thresh) + ", occupied " + num(opt.occupied_thresh));

  MapMetadata yaml = opt.mode == MapMode::Trinary ? trinaryYamlThresholds(opt) : MapMetadata{};
  if (opt.mode != MapMode::Trinary) {
    yaml.occupied_thresh = opt.occupied_thresh;
    yaml.free_thresh = opt.free_thresh;
  }
  yaml.mode = opt.mode;
  yaml.image = yp.stem().string() + (opt.mode == MapMode::Scale ? ".png" : ".pgm");
  const std::string imagePath = (yp.parent_path() / yaml.image).string();

  const std::size_t n = map.cells.size();
  std::vector<std::uint8_t> gray(n), alpha(n, 255);
  const int freeInt = static_cast<int>(std::rint(opt.free_thresh * 100.0));
  const int occInt = static_cast<int>(std::rint(opt.occupied_thresh * 100.0));
  const std::vector<std::uint8_t> levels = opt.mode == MapMode::Scale ? scaleLevels(yaml) : std::vector<std::uint8_t>{};
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const int c = map.at(x, map.height - 1 - y);
      const std::size_t i = static_cast<std::size_t>(y) * map.width + x;
      const bool known = c >= 0 && c <= 100;
      switch (opt.mode) {
        case MapMode::Trinary: gray[i] = !known ? 205 : c <= freeInt ? 254 : c >= occInt ? 0 : 205; break;
        case MapMode::Raw: gray[i] = known ? static_cast<std::uint8_t>(c) : 255; break;
        case MapMode::Scale:
          gray[i] = known ? levels[c] : 128;
          alpha[i] = known ? 255 : 0;
          break;
      }
    }
  }
  if (opt.mode == MapMode::Scale) {
    writeGrayAlphaPng(imagePath, map.width, map.height, gray, alpha);
  } else {
    writePgm(imagePath, GrayImage{map.width, map.height, 255, std::move(gray)});
  }

  core::writeFileAtomic(yamlPath, [&](std::ostream& out) {
    out << "image: " + yamlString(yaml.image) + "\n" + "mode: " + toString(yaml.mode) + "\n" +
               "resolution: " + num(map.resolution) + "\n" + "origin: [" + num(map.origin.x) + ", " +
               num(map.origin.y) + ", 0]\n" + "negate: 0\n" + "occupied_thresh: " + num(yaml.occupied_thresh) + "\n" +
               "free_thresh: " + num(yaml.free_thresh) + "\n";
    // Ours, after map_server's keys (which ignore it): how the map placed a tilted vehicle's beams.
    if (!map.beam_placement.empty()) out << "adit_beam_placement: " << map.beam_placement << "\n";
  });
}

}  // namespace adit::io
