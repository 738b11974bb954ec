#pragma once
// Small synthetic maps for the merge tests: free rectangles, walls one cell thick where free
// ground meets rock, unknown rock.

#include <vector>

#include "engine/core/grid_map.hpp"

namespace adit::test {

struct Rect {
  double x0, y0, x1, y1;  ///< [m]
};

inline core::GridMap paintRooms(const std::vector<Rect>& free, double w, double h, double res = 0.05,
                                core::Pose2 origin = {}) {
  const int W = static_cast<int>(w / res + 0.5), H = static_cast<int>(h / res + 0.5);
  core::GridMap m(W, H, res, origin);
  std::vector<char> isFree(m.cells.size(), 0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double px = origin.x + (x + 0.5) * res, py = origin.y + (y + 0.5) * res;
      for (const auto& r : free)
        if (px > r.x0 && px < r.x1 && py > r.y0 && py < r.y1) isFree[static_cast<std::size_t>(y) * W + x] = 1;
    }
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (isFree[static_cast<std::size_t>(y) * W + x]) {
        m.at(x, y) = 0;
        continue;
      }
      bool near = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (m.inside(x + dx, y + dy) && isFree[static_cast<std::size_t>(y + dy) * W + x + dx]) near = true;
      if (near) m.at(x, y) = 100;
    }
  return m;
}

}  // namespace adit::test
