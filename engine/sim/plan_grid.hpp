#pragma once
// A fine 2D raster of a world's plan: which cells are open (mined out) and which are
// rock, plus the Euclidean distance from every cell to the nearest rock. Walls of the
// room-and-pillar world are built along its open/rock boundaries, and route checks
// use its distances.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace adit::sim {

class PlanGrid {
 public:
  PlanGrid() = default;
  /// Cells of `resolution` [m] covering [origin, origin + size]; all rock at first.
  PlanGrid(const Eigen::Vector2d& origin, const Eigen::Vector2d& size, double resolution);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }

  /// Marks the axis-aligned rectangle [lo, hi] open (or rock).
  void setRect(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, bool open);
  bool open(int ix, int iy) const;  ///< false outside the grid
  bool openAt(double x, double y) const;
  /// Position of the corner (ix, iy) of the cell grid (corner 0,0 = origin).
  Eigen::Vector2d corner(int ix, int iy) const { return origin_ + resolution_ * Eigen::Vector2d(ix, iy); }

  /// Computes the distance field; call after the last setRect.
  void computeDistances();
  /// Distance [m] from (x, y) to the nearest rock cell centre minus half a cell; 0 in rock.
  double clearanceAt(double x, double y) const;

 private:
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double resolution_ = 0.1;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> open_;
  std::vector<float> distance_;  // [m]
};

}  // namespace adit::sim
