#include "engine/sim/truth_map.hpp"

#include <tbb/parallel_for.h>

#include <cmath>
#include <deque>
#include <stdexcept>

namespace adit::sim {

core::GridMap makeTruthMap(const World& world, const RayCaster& rays, const TruthMapSpec& spec,
                           const Eigen::Vector2d& seed, core::Progress* progress) {
  const double res = spec.resolution;
  const Eigen::AlignedBox2d box = world.extent();
  // Origin on the resolution grid, as map_server maps written by Adit are.
  const Eigen::Vector2d lo = ((box.min().array() - spec.margin) / res).floor() * res;
  const Eigen::Vector2d hi = box.max().array() + spec.margin;
  const int w = static_cast<int>(std::ceil((hi.x() - lo.x()) / res));
  const int h = static_cast<int>(std::ceil((hi.y() - lo.y()) / res));
  core::GridMap map(w, h, res, core::Pose2(lo.x(), lo.y(), 0.0), core::GridMap::kUnknown);

  // blockedX[i]: the segment from cell i to its east neighbour crosses a wall; blockedY: north.
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::vector<std::uint8_t> blockedX(n, 0), blockedY(n, 0), wall(n, 0);
  std::vector<double> heights;
  for (int k = 0; k < std::max(1, spec.band_levels); ++k)
    heights.push_back(spec.height_above_floor +
                      (spec.band_levels > 1 ? spec.band_half_height * (2.0 * k / (spec.band_levels - 1) - 1.0) : 0.0));
  const auto centre = [&](int x, int y, double h) {
    const double cx = lo.x() + (x + 0.5) * res, cy = lo.y() + (y + 0.5) * res;
    return Eigen::Vector3f(static_cast<float>(cx), static_cast<float>(cy),
                           static_cast<float>(world.baseFloorHeight(cx, cy) + h));
  };
  if (progress) progress->begin("true 2D map", h, "rows");
  std::vector<std::vector<Eigen::Vector2i>> hitsPerRow(static_cast<std::size_t>(h));
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x)
      for (const double band : heights) {
        const Eigen::Vector3f c = centre(x, y, band);
        for (int dir = 0; dir < 2; ++dir) {
          const int nx = x + (dir == 0), ny = y + (dir == 1);
          if (nx >= w || ny >= h) continue;
          const Eigen::Vector3f d = centre(nx, ny, band) - c;
          const float len = d.norm();
          const RayHit hit = rays.cast(c, d / len, 0.0f, len);
          if (!hit.hit) continue;
          (dir == 0 ? blockedX : blockedY)[static_cast<std::size_t>(y) * w + x] = 1;
          const Eigen::Vector3f p = c + d / len * hit.range;
          hitsPerRow[static_cast<std::size_t>(y)].emplace_back(static_cast<int>(std::floor((p.x() - lo.x()) / res)),
                                                               static_cast<int>(std::floor((p.y() - lo.y()) / res)));
        }
      }
    if (progress) progress->advance();
  });
  for (const auto& row : hitsPerRow)
    for (const auto& c : row)
      if (map.inside(c.x(), c.y())) wall[static_cast<std::size_t>(c.y()) * w + c.x()] = 1;

  const int sx = static_cast<int>(std::floor((seed.x() - lo.x()) / res));
  const int sy = static_cast<int>(std::floor((seed.y() - lo.y()) / res));
  if (!map.inside(sx, sy)) throw std::invalid_argument("truth map seed lies outside the map");
  std::vector<std::uint8_t> seen(n, 0);
  std::deque<Eigen::Vector2i> queue{{sx, sy}};
  seen[static_cast<std::size_t>(sy) * w + sx] = 1;
  while (!queue.empty()) {
    const Eigen::Vector2i c = queue.front();
    queue.pop_front();
    const std::size_t i = static_cast<std::size_t>(c.y()) * w + c.x();
    const auto visit = [&](int x, int y, bool blocked) {
      if (blocked || !map.inside(x, y)) return;
      const std::size_t j = static_cast<std::size_t>(y) * w + x;
      if (seen[j]) return;
      seen[j] = 1;
      queue.emplace_back(x, y);
    };
    visit(c.x() + 1, c.y(), blockedX[i]);
    visit(c.x(), c.y() + 1, blockedY[i]);
    if (c.x() > 0) visit(c.x() - 1, c.y(), blockedX[i - 1]);
    if (c.y() > 0) visit(c.x(), c.y() - 1, blockedY[i - static_cast<std::size_t>(w)]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (wall[i])
      map.cells[i] = 100;
    else if (seen[i])
      map.cells[i] = 0;
  }
  if (progress) progress->finish();
  return map;
}

}  // namespace adit::sim
