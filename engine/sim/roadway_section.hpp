#pragma once
// The cross-section of the coal roadway as a closed profile in section coordinates
// (y lateral, positive to the left; z up from the floor), shared by the roadway and its
// cross-cut stubs. Order: the floor from the right corner to the left, the left wall up,
// the roof from left to right, the right wall down. Floor and roof use the same lateral
// positions (symmetric, with 0 in the middle), which is what lets a cross-cut's vault
// meet the roadway's roof on shared vertices.

#include <Eigen/Core>
#include <vector>

namespace adit::sim {

class RoadwaySection {
 public:
  RoadwaySection(bool arched, double width, double height);

  bool arched() const { return arched_; }
  double width() const { return width_; }
  double height() const { return height_; }
  double wallHeight() const { return wall_height_; }
  /// Roof height above the floor at lateral offset y (|y| <= width / 2).
  double roofAt(double y) const;

  int lateralSegments() const { return m_; }  ///< m, even
  int wallSegments() const { return nw_; }
  const std::vector<double>& lateral() const { return lateral_; }  ///< m + 1 values, ascending, symmetric

  std::size_t size() const { return points_.size(); }  ///< N = 2 m + 2 nw
  const Eigen::Vector2d& point(std::size_t k) const { return points_[k % points_.size()]; }
  /// Outward (into the rock) unit normal; horizontal at the floor corners so the floor stays flat.
  const Eigen::Vector2d& normal(std::size_t k) const { return normals_[k % normals_.size()]; }
  /// Whether the rock roughness displaces this point (not the floor's inner points).
  bool rough(std::size_t k) const {
    const std::size_t i = k % size();
    return i == 0 || i >= static_cast<std::size_t>(m_);
  }

  std::size_t floorIndex(int iy) const { return static_cast<std::size_t>(iy); }
  std::size_t roofIndex(int iy) const { return static_cast<std::size_t>(m_ + nw_ + (m_ - iy)); }
  /// Wall of `side` (+1 left, -1 right), j = 0 at the floor .. nw at the top.
  std::size_t wallIndex(int side, int j) const;
  /// Whether profile segment k -> k+1 lies on the floor / on the wall of `side` / on the roof.
  bool floorSegment(std::size_t k) const { return k < static_cast<std::size_t>(m_); }
  bool wallSegment(int side, std::size_t k) const;
  bool roofSegment(std::size_t k) const;

 private:
  bool arched_;
  double width_, height_, wall_height_;
  int m_, nw_;
  std::vector<double> lateral_;
  std::vector<Eigen::Vector2d> points_, normals_;
};

}  // namespace adit::sim
