#include "engine/review/findings.hpp"

#include <fmt/format.h>

#include <cmath>

#include "engine/review/detectors.hpp"

namespace adit::review {

bool isSeverity(const std::string& s) { return s == "blocking" || s == "warning" || s == "info"; }
bool isStatus(const std::string& s) { return s == "open" || s == "accepted" || s == "fixed" || s == "noted"; }

std::vector<Finding> findFindings(const ReviewInput& in) {
  const core::GridMap& map = *in.map;
  const ReviewParams& p = in.params;
  const CellMasks m = cellMasks(map, p);
  std::vector<Finding> all;
  const auto add = [&all](std::vector<Finding> found) {
    for (Finding& f : found) all.push_back(std::move(f));
  };
  add(findDoubleWalls(map, m, p));
  add(findUnknownHoles(map, m, p));
  add(findSeeThrough(map, m, p));
  add(findSpeckle(map, m, p));
  // What the update changed is newer than the previous version and the 3D map: not compared.
  const cv::Mat excluded =
      polygonMask(in.changed, map, static_cast<int>(std::lround(p.change_margin / map.resolution)));
  if (in.cloud) add(findMismatch3d(map, m, WallBand{in.cloud, in.cloud_to_map, in.lidar_height}, excluded, p));
  if (in.previous) add(findVersionDisagreement(map, m, *in.previous, excluded, p));
  for (std::size_t i = 0; i < all.size(); ++i) all[i].id = fmt::format("F{:03d}", i + 1);
  return all;
}

}  // namespace adit::review
