#pragma once
// The survey cloud itself, for planes fitted to a scan point's nearest survey points (the
// fine step's knn planes). A voxel plane mixes whatever shares its cell: on an arched
// roadway a steel set's face and the lagging 0.13 m behind it, which the survey samples
// evenly and a scan does not (the sets hide the lagging), so the mixed planes lift the pose.
// Planes through the few nearest survey points follow the set and the lagging apart.
//
// The points sit in a grid of cells twice the radius, sorted by cell, so the nearest points
// within the radius of a query lie in the 8 cells nearest it.

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "engine/lio/plane_map.hpp"
#include "engine/lio/voxel_key.hpp"

namespace adit::correct {

class SurveyPoints {
 public:
  static constexpr int kMaxNeighbours = 16;

  /// radius: the farthest neighbour a plane may use [m] (half the grid's cell size).
  SurveyPoints(std::vector<Eigen::Vector3f> points, double radius);

  /// The plane through the k (<= kMaxNeighbours) survey points nearest q within the radius;
  /// false (plane untouched) when fewer are found, or they are thicker than maxThickness or lie
  /// along a line.
  bool planeNear(const Eigen::Vector3d& q, int k, double maxThickness, lio::VoxelPlane& plane) const;

  std::size_t size() const { return points_.size(); }
  double radius() const { return radius_; }
  /// The points, sorted by cell (what the index cache stores).
  const std::vector<Eigen::Vector3f>& points() const { return points_; }
  std::size_t memoryBytes() const;

 private:
  struct Span {
    std::uint32_t begin = 0, count = 0;
  };
  double radius_, inv_;
  std::vector<Eigen::Vector3f> points_;  // float: 0.1 mm at 1 km from the origin
  std::unordered_map<lio::VoxelKey, Span, lio::VoxelKeyHash> cells_;
};

}  // namespace adit::correct
