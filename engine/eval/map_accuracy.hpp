#pragma once
// Accuracy of a 3D map against the true surface: for every map point, brought into the
// reference frame by the trajectory alignment, the distance to the true surface sampled by
// a reference cloud (the simulator's world_truth.pcd). The distance is point-to-plane
// against the 5 nearest reference points where they are planar, so that the reference's
// own sampling spacing does not count as map error; point-to-point elsewhere. A map with
// doubled walls shows up as a heavy tail (the 95th percentile).

#include "engine/core/point_cloud.hpp"
#include "engine/eval/alignment.hpp"
#include "engine/eval/statistics.hpp"

namespace adit::eval {

struct MapAccuracy {
  Statistics distance;        ///< [m], distances beyond max_distance counted as max_distance
  double p95 = 0;             ///< [m] 95th percentile
  double within_10cm = 0;     ///< share of map points within 0.10 m of the true surface
  double max_distance = 0.5;  ///< [m] the cap
  std::size_t map_points = 0, reference_points = 0;
};

/// Throws core::Error when either cloud is empty.
MapAccuracy mapAccuracy(const core::PointCloud& map, const core::PointCloud& reference, const Similarity& alignment,
                        double maxDistance = 0.5);

}  // namespace adit::eval
