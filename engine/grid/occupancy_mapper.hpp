#pragma once
// Occupancy mapping with known poses: a log-odds grid that grows as rays reach new
// ground. Each scan's returns add log(p_hit / (1 - p_hit)) to their cell, and the cells a
// beam passes through (Amanatides-Woo traversal, the whole ray for a max-range beam) add
// log(p_miss / (1 - p_miss)); a cell changes at most once per scan and a return wins
// over a pass-through in the same scan. Values are clamped to [p_min, p_max].

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "engine/core/grid_map.hpp"
#include "engine/grid/grid_params.hpp"
#include "engine/grid/scan_rays.hpp"

namespace adit::grid {

/// A rectangle of cells in global cell indices (cell (i, j) covers [i res, (i+1) res)).
struct CellBox {
  int x0 = 0, y0 = 0, width = 0, height = 0;
};

class OccupancyMapper {
 public:
  explicit OccupancyMapper(const MappingParams& p);

  /// Adds one scan's rays (all from the same scan: one update per cell).
  void insert(const std::vector<Ray>& rays);

  /// The map: -1 where no ray reached, else the occupancy probability in percent, cropped
  /// to the observed cells; the origin lies on the resolution grid.
  core::GridMap occupancy() const;
  /// Log-odds of the cell holding world point p (0 if never observed).
  float logOdds(const Eigen::Vector2d& p) const;
  /// 1 where the log-odds exceed `threshold`, 0 elsewhere, over `box` (row-major, row 0 = y0).
  std::vector<std::uint8_t> occupiedMask(const CellBox& box, float threshold) const;
  /// The global cell holding world point p.
  Eigen::Vector2i cellOf(const Eigen::Vector2d& p) const;
  double resolution() const { return res_; }
  std::size_t cellsUpdated() const { return updates_; }

 private:
  void ensure(int x0, int y0, int x1, int y1);
  std::size_t index(int gx, int gy) const {
    return static_cast<std::size_t>(gy - oy_) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(gx - ox_);
  }

  // 4 bytes a cell, so that a ray's traversal touches few cache lines: log-odds in fixed
  // point (kScale per unit) and the last scan that changed the cell (0 = never observed;
  // renumbered when the 16-bit counter wraps).
  struct Cell {
    std::int16_t l = 0;
    std::uint16_t s = 0;
  };
  static constexpr float kScale = 4096.f;
  void nextScan();

  double res_;
  std::int16_t l_hit_, l_miss_, l_min_, l_max_;
  int ox_ = 0, oy_ = 0, w_ = 0, h_ = 0;  // global index of the storage's cell (0, 0), and its size
  std::vector<Cell> cells_;
  std::uint16_t scan_ = 0;
  std::size_t updates_ = 0;
};

}  // namespace adit::grid
