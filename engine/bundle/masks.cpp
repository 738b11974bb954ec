#include "engine/bundle/masks.hpp"

#include <fmt/format.h>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/io/grid_map_file.hpp"

namespace adit::bundle {
namespace {

constexpr double kAbsoluteStep = 0.1;  // [m/s] per mask unit

cv::Mat zoneMask(const Zone& z, const core::GridMap& g) {
  cv::Mat mask = cv::Mat::zeros(g.height, g.width, CV_8U);
  std::vector<cv::Point> pts;
  for (const Eigen::Vector2d& v : z.polygon)
    pts.emplace_back(static_cast<int>(std::floor((v.x() - g.origin.x) / g.resolution)),
                     static_cast<int>(std::floor((v.y() - g.origin.y) / g.resolution)));
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{pts}, 255);
  return mask;
}

}  // namespace

Masks rasterise(const ZoneSet& zones, const core::GridMap& g) {
  Masks m;
  const core::Pose2 origin(g.origin.x, g.origin.y, 0);
  m.keepout = core::GridMap(g.width, g.height, g.resolution, origin, 0);
  m.speed = core::GridMap(g.width, g.height, g.resolution, origin, 0);
  bool percent = false, absolute = false;
  for (const Zone& z : zones.zones) {
    if (z.type != "speed") continue;
    percent = percent || z.percent > 0;
    absolute = absolute || z.speed_mps > 0;
  }
  if (percent && absolute)
    throw core::Error("", "speed zones",
                      "mix percent and absolute limits; one speed mask has one kind (nav2 filter type)");
  m.speed_info = absolute ? FilterInfo{2, 0, kAbsoluteStep} : FilterInfo{1, 100, -1};
  for (const Zone& z : zones.zones) {
    const cv::Mat mask = zoneMask(z, g);
    int value = 100;
    if (z.type == "speed")
      value = z.percent > 0 ? static_cast<int>(std::lround(100 - z.percent))
                            : static_cast<int>(std::lround(z.speed_mps / kAbsoluteStep));
    value = std::clamp(value, 1, 100);  // 0 would mean "no limit"
    core::GridMap& target = z.type == "keepout" ? m.keepout : m.speed;
    (z.type == "keepout" ? m.has_keepout : m.has_speed) = true;
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x) {
        if (!mask.at<std::uint8_t>(y, x)) continue;
        std::int8_t& c = target.at(x, y);
        if (z.type == "keepout") {
          c = 100;
        } else if (c == 0 || speedLimitOf(value, m.speed_info) < speedLimitOf(c, m.speed_info)) {
          c = static_cast<std::int8_t>(value);  // the lower limit where zones overlap
        }
      }
  }
  return m;
}

double speedLimitOf(int v, const FilterInfo& info) { return v == 0 ? 0.0 : info.base + info.multiplier * v; }

std::vector<std::string> writeMasks(const std::string& dir, const Masks& m) {
  std::vector<std::string> files;
  std::string info = "# nav2 costmap_filter_info_server parameters for the masks of this bundle\n";
  if (m.has_keepout) {
    io::MapWriteOptions trinary;
    io::writeGridMap(dir + "/keepout_mask.yaml", m.keepout, trinary);
    files.insert(files.end(), {"keepout_mask.yaml", "keepout_mask.pgm"});
    info += fmt::format(
        "keepout_filter_info_server:\n  ros__parameters:\n    type: {}\n    filter_info_topic: "
        "\"keepout_filter_info\"\n    mask_topic: \"keepout_filter_mask\"\n    base: {:.1f}\n    multiplier: "
        "{:.1f}\n",
        m.keepout_info.type, m.keepout_info.base, m.keepout_info.multiplier);
  }
  if (m.has_speed) {
    io::MapWriteOptions scale;
    scale.mode = io::MapMode::Scale;
    scale.occupied_thresh = 1.0;  // scale mode keeps every value from 0 to 100
    scale.free_thresh = 0.0;
    io::writeGridMap(dir + "/speed_mask.yaml", m.speed, scale);
    files.insert(files.end(), {"speed_mask.yaml", "speed_mask.png"});
    info += fmt::format(
        "speed_filter_info_server:\n  ros__parameters:\n    type: {}\n    filter_info_topic: \"speed_filter_info\"\n"
        "    mask_topic: \"speed_filter_mask\"\n    base: {:.1f}\n    multiplier: {:.1f}\n",
        m.speed_info.type, m.speed_info.base, m.speed_info.multiplier);
  }
  core::writeFileAtomic(dir + "/filter_info.yaml", info);
  files.push_back("filter_info.yaml");
  return files;
}

}  // namespace adit::bundle
