#pragma once
// The global (prior) map as registration needs it: planes per voxel at the two
// resolutions of the two-step correction, built once from the survey cloud. Reuses the
// LIO's PlaneMap: a point is compared with the plane of the cell it falls in, which does
// not slide along a rough roadway wall the way a plane re-fitted around each point does.

#include <memory>
#include <string>

#include "engine/core/point_cloud.hpp"
#include "engine/correct/correct_params.hpp"
#include "engine/lio/plane_map.hpp"

namespace adit::correct {

struct MapIndexStats {
  std::size_t points = 0, non_finite = 0;
  std::size_t coarse_cells = 0, fine_cells = 0;
  std::size_t fine_planes = 0;  ///< fine cells with a plane
  double build_s = 0;
  /// Not empty when most fine cells are too sparse for a plane: the map's density does not
  /// suit the chosen voxel sizes (says the numbers).
  std::string warning;
};

class MapIndex {
 public:
  /// Throws core::Error(source, ...) for an empty map or one without a finite point.
  MapIndex(const core::PointCloud& map, const RegistrationParams& p, const std::string& source);

  const lio::PlaneMap& coarse() const { return *coarse_; }
  const lio::PlaneMap& fine() const { return *fine_; }
  const MapIndexStats& stats() const { return stats_; }

 private:
  std::unique_ptr<lio::PlaneMap> coarse_, fine_;
  MapIndexStats stats_;
};

}  // namespace adit::correct
