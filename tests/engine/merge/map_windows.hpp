#pragma once
// Update maps made outside Adit, for the merge tests and the merge matrix (tests/bench): a
// window of a clean map (one-cell walls, as a hand-drawn map or another tool's has them) cut
// out in another frame, optionally with its rock painted solid; and a map's walls made thick
// as a map built from scans has them.

#include <cmath>

#include "engine/core/grid_map.hpp"

namespace adit::test {

/// The `size` x `size` m window of `a` at (x0, y0) of a frame placed in A by aFromB: every
/// window cell takes the A cell under its centre; rock (unknown) painted occupied if asked.
inline core::GridMap windowOf(const core::GridMap& a, double x0, double y0, double size, const core::Pose2& aFromB,
                              bool paintRock) {
  const int n = static_cast<int>(size / a.resolution);
  core::GridMap b(n, n, a.resolution, core::Pose2(x0, y0, 0));
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const Eigen::Vector2d q = aFromB * Eigen::Vector2d(x0 + (x + 0.5) * a.resolution, y0 + (y + 0.5) * a.resolution);
      const int ax = static_cast<int>(std::floor((q.x() - a.origin.x) / a.resolution)),
                ay = static_cast<int>(std::floor((q.y() - a.origin.y) / a.resolution));
      b.at(x, y) = a.inside(ax, ay) ? a.at(ax, ay) : -1;
      if (paintRock && b.at(x, y) < 0) b.at(x, y) = 100;
    }
  return b;
}

/// Walls grown by `cells` into the rock behind them (their face on the free side stays).
inline core::GridMap thickWalls(const core::GridMap& m, int cells) {
  core::GridMap out = m;
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x)
      if (m.at(x, y) < 0)
        for (int dy = -cells; dy <= cells; ++dy)
          for (int dx = -cells; dx <= cells; ++dx)
            if (m.inside(x + dx, y + dy) && m.at(x + dx, y + dy) == 100) out.at(x, y) = 100;
  return out;
}

}  // namespace adit::test
