#pragma once
// Planes of the local map, one per voxel: each cell accumulates the moments (count, sum,
// sum of outer products) of the points that fall into it and fits its plane from all of
// them. A scan point is compared with the plane of the cell it lies in, so the plane does
// not depend on where the point happens to be (a k-nearest-neighbour plane is re-fitted
// around the point itself and follows it along a rough wall: that gave the filter
// along-roadway information that was not there and made it keep the prediction).

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "engine/lio/voxel_key.hpp"

namespace adit::lio {

struct VoxelPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0;     ///< normal . x + offset = 0 on the plane
  double thickness = 0;  ///< [m] standard deviation of the cell's points from the plane
  int points = 0;
};

/// The plane through points of these moments (count, sum, sum of outer products): false when
/// fewer than minPoints, thicker than maxThickness, or along a line (one scan ring).
bool planeFromMoments(int n, const Eigen::Vector3d& sum, const Eigen::Matrix3d& outer, int minPoints,
                      double maxThickness, VoxelPlane& plane);

class PlaneMap {
 public:
  /// maxPoints: a cell stops accumulating after this many points (its plane is settled).
  PlaneMap(double voxel, int maxPoints, double maxThickness);

  void insert(const std::vector<Eigen::Vector3d>& points);
  /// The plane of the cell containing q, or null when the cell has too few points or is
  /// not planar (thicker than maxThickness, or its points lie along a line).
  const VoxelPlane* planeAt(const Eigen::Vector3d& q) const;
  /// Drops every cell whose points' mean is farther than radius from centre.
  std::size_t removeFarFrom(const Eigen::Vector3d& centre, double radius);
  std::size_t size() const { return cells_.size(); }
  /// Heap bytes of the cells and the hash table (an estimate of the node overhead included).
  std::size_t memoryBytes() const {
    return cells_.size() * (sizeof(std::pair<const Key, Cell>) + 2 * sizeof(void*)) +
           cells_.bucket_count() * sizeof(void*);
  }
  /// How many cells have a plane, and how many hold fewer points than a plane needs.
  struct Census {
    std::size_t planes = 0, sparse = 0;
  };
  Census census() const;
  static constexpr int kMinPoints = 8;  ///< fewest points a cell fits a plane from

  /// A cell's accumulated moments: all a cell is, so a map can be saved and restored
  /// exactly (the correction's index cache).
  struct CellMoments {
    VoxelKey key{0, 0, 0};
    int n = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  };
  /// Every cell, ordered by key (a hash map's order is not reproducible).
  std::vector<CellMoments> moments() const;
  /// Adds a saved cell; replaces a cell with the same key.
  void restore(const CellMoments& m);

 private:
  using Key = VoxelKey;
  struct Cell {
    int n = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    mutable bool fitted = false, valid = false;
    mutable VoxelPlane plane;
  };
  Key keyOf(const Eigen::Vector3d& p) const { return voxelKeyOf(p, inv_); }
  void fit(const Cell& c) const;

  double inv_;
  int max_points_;
  double max_thickness_;
  std::unordered_map<Key, Cell, VoxelKeyHash> cells_;
};

}  // namespace adit::lio
