#pragma once
// A 2D occupancy grid with the semantics of nav_msgs/OccupancyGrid: each cell is -1
// (unknown) or an occupancy probability in percent 0..100. Cell (0, 0) is the
// bottom-left cell; its lower-left corner sits at `origin` (yaw ignored by nav2, and
// written as 0 by Adit).

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/pose.hpp"

namespace adit::core {

struct GridMap {
  static constexpr std::int8_t kUnknown = -1;

  int width = 0;                   ///< cells along x
  int height = 0;                  ///< cells along y
  double resolution = 0.05;        ///< [m / cell]
  Pose2 origin;                    ///< world pose of the lower-left corner of cell (0, 0)
  std::vector<std::int8_t> cells;  ///< row-major, row 0 at the bottom; width * height
  /// How the map placed a tilted vehicle's 2D beams: "flat" (in the body's plane, the LHD
  /// paper's flattened grid), "tilted" (where the tilted laser fired them), or "" (not said:
  /// another tool's map). `adit localize` places its own beams the same way. Kept by copies,
  /// edits and merges; the YAML's key adit_beam_placement.
  std::string beam_placement;

  GridMap() = default;
  GridMap(int w, int h, double res, Pose2 org, std::int8_t fill = kUnknown)
      : width(w), height(h), resolution(res), origin(org), cells(static_cast<std::size_t>(w) * h, fill) {}

  std::int8_t& at(int x, int y) { return cells[static_cast<std::size_t>(y) * width + x]; }
  std::int8_t at(int x, int y) const { return cells[static_cast<std::size_t>(y) * width + x]; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
};

}  // namespace adit::core
