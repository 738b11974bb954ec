#include "engine/grid/slice_baseline.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace adit::grid {

core::GridMap sliceMap(const core::PointCloud& cloud, double height, const core::Pose2& A, const SliceParams& p,
                       double resolution) {
  if (cloud.empty()) return core::GridMap(1, 1, resolution, core::Pose2(0, 0, 0));
  std::vector<Eigen::Vector2d> xy(cloud.size());
  Eigen::AlignedBox2d box;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    xy[i] = A * Eigen::Vector2d(cloud.points[i].x(), cloud.points[i].y());
    box.extend(xy[i]);
  }
  const int x0 = static_cast<int>(std::floor(box.min().x() / resolution)) - 2;
  const int y0 = static_cast<int>(std::floor(box.min().y() / resolution)) - 2;
  const int w = static_cast<int>(std::floor(box.max().x() / resolution)) + 3 - x0;
  const int h = static_cast<int>(std::floor(box.max().y() / resolution)) + 3 - y0;
  std::vector<int> inSlice(static_cast<std::size_t>(w) * h, 0), column(static_cast<std::size_t>(w) * h, 0);
  const double lo = height - 0.5 * p.thickness, hi = height + 0.5 * p.thickness;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const int cx = static_cast<int>(std::floor(xy[i].x() / resolution)) - x0;
    const int cy = static_cast<int>(std::floor(xy[i].y() / resolution)) - y0;
    const std::size_t k = static_cast<std::size_t>(cy) * w + cx;
    const double z = cloud.points[i].z();
    ++column[k];
    if (z >= lo && z <= hi) ++inSlice[k];
  }
  core::GridMap map(w, h, resolution, core::Pose2(x0 * resolution, y0 * resolution, 0.0));
  for (std::size_t k = 0; k < map.cells.size(); ++k) {
    if (inSlice[k] >= p.min_points)
      map.cells[k] = 100;
    else if (column[k] > 0 && inSlice[k] == 0)
      map.cells[k] = 0;
  }
  return map;
}

}  // namespace adit::grid
