#pragma once
// The map as the filter sees it: per cell the distance to the nearest occupied cell
// (Euclidean distance transform, cut off at max_occ_dist) and, precomputed from it, the
// likelihood-field probability of a beam ending there,
//   pz = z_hit * exp(-d^2 / (2 sigma_hit^2)) + z_rand / max_range   (Thrun et al., nav2),
// as pz^3 (nav2 combines the beams of a scan as p = 1 + sum(pz^3)) and as log(pz) (for the
// product of independent beams). Each cell holds its distance as a one-byte code (4 MB for a
// 2400 x 1800 map, so that it stays in cache) and two 256-entry tables decode it: weighing a
// beam is two lookups. Points off the map count as max_occ_dist away.
// Also the free cells (for random particles) and ray casting for the beam model.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/core/grid_map.hpp"

namespace adit::amcl {

struct LaserParams;

enum class CellState : std::uint8_t { Free, Occupied, Unknown };

class LikelihoodField {
 public:
  /// Cells >= 65 % are occupied, 0..25 % free, the rest (and -1) unknown.
  LikelihoodField(const core::GridMap& map, const LaserParams& p);

  int width() const { return w_; }
  int height() const { return h_; }
  double resolution() const { return res_; }
  Eigen::Vector2d origin() const { return {ox_, oy_}; }
  double maxDistance() const { return max_dist_; }

  /// Cell of a map-frame point; false when it is off the map.
  bool cellOf(double x, double y, int& cx, int& cy) const {
    const double fx = (x - ox_) * inv_res_, fy = (y - oy_) * inv_res_;
    if (!(fx >= 0 && fy >= 0)) return false;  // also NaN; truncation is floor from here on
    cx = static_cast<int>(fx), cy = static_cast<int>(fy);
    return cx < w_ && cy < h_;
  }
  /// pz^3 of a beam ending at (x, y).
  float pzCubed(double x, double y) const { return pz3_table_[codeAt(x, y)]; }
  /// log(pz) of a beam ending at (x, y).
  float logPz(double x, double y) const { return log_pz_table_[codeAt(x, y)]; }
  /// Distance to the nearest occupied cell [m] (max_occ_dist off the map or farther).
  float distance(double x, double y) const {
    int cx, cy;
    return cellOf(x, y, cx, cy) ? dist_[static_cast<std::size_t>(cy) * w_ + cx] : static_cast<float>(max_dist_);
  }
  CellState state(double x, double y) const {
    int cx, cy;
    return cellOf(x, y, cx, cy) ? state_[static_cast<std::size_t>(cy) * w_ + cx] : CellState::Unknown;
  }
  CellState stateAt(int cx, int cy) const { return state_[static_cast<std::size_t>(cy) * w_ + cx]; }
  /// Centre of cell (cx, cy) in the map frame.
  Eigen::Vector2d cellCentre(int cx, int cy) const { return {ox_ + (cx + 0.5) * res_, oy_ + (cy + 0.5) * res_}; }
  /// For the measurement loop: the distance codes (row-major, width() x height(); code 255 is
  /// also the value off the map) and their tables.
  const std::uint8_t* codes() const { return code_.data(); }
  const float* pzCubedTable() const { return pz3_table_; }
  const float* logPzTable() const { return log_pz_table_; }
  /// Indices (cy * width + cx) of the free cells.
  const std::vector<std::uint32_t>& freeCells() const { return free_; }
  /// Range along a ray from (x, y) at angle a to the first occupied cell, up to maxRange
  /// (the beam model's expected reading; unknown cells are passed through).
  double castRay(double x, double y, double a, double maxRange) const;

 private:
  int w_ = 0, h_ = 0;
  double res_ = 0.05, inv_res_ = 20, ox_ = 0, oy_ = 0, max_dist_ = 2;
  std::uint8_t codeAt(double x, double y) const {
    int cx, cy;
    return cellOf(x, y, cx, cy) ? code_[static_cast<std::size_t>(cy) * w_ + cx] : std::uint8_t{255};
  }

  std::vector<float> dist_;
  std::vector<std::uint8_t> code_;
  float pz3_table_[256] = {}, log_pz_table_[256] = {};
  std::vector<CellState> state_;
  std::vector<std::uint32_t> free_;
};

}  // namespace adit::amcl
