#pragma once
// The local map of the odometry: an incremental voxel hash map (in the spirit of iVox and
// kiss-icp's VoxelHashMap). Each cell of `spacing` metres keeps the first point that falls
// into it, so the map stays downsampled as it grows; nearest neighbours come from the 27
// cells around a query. Far regions are removed as the vehicle moves, which bounds the
// memory on long runs (the growth users report for FAST-LIO2 cannot happen here).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "engine/lio/voxel_key.hpp"

namespace adit::lio {

class VoxelMap {
 public:
  static constexpr int kMaxNeighbours = 16;

  /// keepFirst: a cell keeps its first point; otherwise the point nearest its centre.
  explicit VoxelMap(double spacing = 0.5, bool keepFirst = true);

  /// Adds world points (see the constructor for which point a cell keeps).
  void insert(const std::vector<Eigen::Vector3d>& points);
  /// Up to k (<= kMaxNeighbours) nearest points within maxDistance, nearest first.
  int nearest(const Eigen::Vector3d& q, int k, double maxDistance,
              std::array<Eigen::Vector3d, kMaxNeighbours>& out) const;
  /// Drops every cell farther than radius from centre (planar + vertical distance).
  std::size_t removeFarFrom(const Eigen::Vector3d& centre, double radius);

  std::size_t size() const { return cells_.size(); }
  bool empty() const { return cells_.empty(); }
  double spacing() const { return spacing_; }
  std::vector<Eigen::Vector3d> points() const;
  /// Approximate heap use [bytes].
  std::size_t memoryBytes() const;

 private:
  using Key = VoxelKey;
  Key keyOf(const Eigen::Vector3d& p) const { return voxelKeyOf(p, inv_); }

  double spacing_;
  double inv_;
  bool keep_first_;
  std::unordered_map<Key, Eigen::Vector3d, VoxelKeyHash> cells_;
};

/// Voxel-grid downsampling: one point per cell (the first seen), order kept.
std::vector<Eigen::Vector3d> voxelDownsample(const std::vector<Eigen::Vector3d>& points, double voxel);
/// The same, as indices of the kept points.
std::vector<std::size_t> voxelDownsampleIndices(const std::vector<Eigen::Vector3d>& points, double voxel);

}  // namespace adit::lio
