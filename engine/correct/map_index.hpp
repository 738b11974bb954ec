#pragma once
// The global (prior) map as registration needs it: planes per voxel at the two
// resolutions of the two-step correction, built once from the survey cloud. Reuses the
// LIO's PlaneMap: a point is compared with the plane of the cell it falls in. With
// registration.fine.planes: knn it also keeps the survey points themselves, for the planes
// through a scan point's nearest ones that end the fine step (survey_points.hpp), unless the
// survey is too sparse for them (MapIndexStats::knn_share).

#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/point_cloud.hpp"
#include "engine/correct/correct_params.hpp"
#include "engine/correct/survey_points.hpp"
#include "engine/lio/plane_map.hpp"

namespace adit::correct {

struct MapIndexStats {
  std::size_t points = 0, non_finite = 0;
  std::size_t coarse_cells = 0, fine_cells = 0;
  std::size_t fine_planes = 0;                                                   ///< fine cells with a plane
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();  ///< [m] bounding box
  std::size_t survey_points = 0;  ///< kept for the fine step's knn planes (0 with voxel planes)
  /// knn planes: how the survey's own points fare as queries (a sample of them): the share
  /// with a plane. Under kMinKnnShare the survey is too sparse (or rough) for knn planes, the
  /// points are not kept and the fine step uses the cells' planes; fine_planes_note says so.
  double knn_share = 0;
  std::string fine_planes_note;
  std::size_t memory_bytes = 0;  ///< both plane maps, the floor columns and the survey points
  double build_s = 0;
  /// Not empty when most fine cells are too sparse for a plane: the map's density does not
  /// suit the chosen voxel sizes (says the numbers).
  std::string warning;
};

/// The lowest map point of a 1 m x 1 m column: where the floor is (candidate start poses).
struct FloorColumn {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double floor_z = 0;
};

class MapIndex {
 public:
  static constexpr double kColumnSize = 1.0;  ///< [m]
  static constexpr double kMinKnnShare = 0.5;

  /// Throws core::Error(source, ...) for an empty map or one without a finite point.
  /// droppedNonFinite: points the reader already dropped for a NaN or Inf coordinate.
  MapIndex(const core::PointCloud& map, const RegistrationParams& p, const std::string& source,
           std::size_t droppedNonFinite = 0);

  const lio::PlaneMap& coarse() const { return *coarse_; }
  const lio::PlaneMap& fine() const { return *fine_; }
  /// The survey points when registration.fine.planes is knn, else null.
  const SurveyPoints* survey() const { return survey_.get(); }
  const MapIndexStats& stats() const { return stats_; }
  const std::vector<FloorColumn>& columns() const { return columns_; }
  /// Whether p lies within the map's bounding box grown by margin.
  bool covers(const Eigen::Vector3d& p, double margin) const;

  /// The whole index as bytes in this build's layout (see map_index_cache.hpp), and back.
  /// read() throws core::Error naming `source` when the bytes are not a complete index.
  void write(std::ostream& out) const;
  static MapIndex read(std::string_view bytes, const RegistrationParams& p, const std::string& source);

 private:
  MapIndex() = default;
  void makePlaneMaps(const RegistrationParams& p);  ///< empty coarse and fine plane maps

  std::unique_ptr<lio::PlaneMap> coarse_, fine_;
  std::unique_ptr<SurveyPoints> survey_;
  MapIndexStats stats_;
  std::vector<FloorColumn> columns_;
};

}  // namespace adit::correct
