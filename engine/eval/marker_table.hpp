#pragma once
// The distance-marker tables of the drone paper. Table 1: for a flight that takes off at
// one marker, the estimate's accumulated error at every marker ahead of it, when the
// reference passes the marker (closest approach of the reference's planar path to the
// marker), split into along-track (signed, positive = the estimate is ahead in the
// reference's direction of travel), lateral (positive = to the left), vertical and 3D.
// Table 2: each marker's true position against where the estimate puts it.
// The estimate is not fitted to the reference: by default only its first pose is placed
// on the reference (origin alignment, as a LIO estimate starts at the take-off pose), so
// the errors are the drift accumulated since take-off.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/core/trajectory.hpp"
#include "engine/eval/marker_file.hpp"

namespace adit::eval {

struct MarkerTableParams {
  bool origin_align = true;        ///< place the estimate's first pose on the reference; false: already in its frame
  double max_pass_distance = 3.0;  ///< [m] planar distance within which the reference passes a marker
  double end_tolerance = 0.5;      ///< [m] a marker further than this beyond either end of the path is not reached
  double direction_window = 1.0;   ///< [m] of path either side of the pass giving the direction of travel
  double offset = 0.0;             ///< [s] added to the estimate's stamps (as AssociationParams::offset)
};

struct MarkerRow {
  std::string id;
  double distance_m = 0;      ///< the marker's chainage
  double from_takeoff_m = 0;  ///< distance_m - the take-off marker's chainage
  bool reached = false;       ///< the reference passes the marker
  bool estimated = false;     ///< the estimate covers the pass time (errors below are valid)
  double pass_offset_m = 0;   ///< planar distance of the reference from the marker at the pass
  core::Stamp pass_time;
  Eigen::Vector3d ref_position = Eigen::Vector3d::Zero(), est_position = Eigen::Vector3d::Zero();
  double along = 0, lateral = 0, vertical = 0, norm = 0;  ///< [m] est - ref at the pass
  Eigen::Vector3d marker_true = Eigen::Vector3d::Zero();
  Eigen::Vector3d marker_estimated = Eigen::Vector3d::Zero();  ///< T_est * T_ref^-1 * marker_true at the pass
};

struct MarkerTable {
  std::string takeoff_id;
  double takeoff_distance_m = 0;
  double takeoff_offset_m = 0;  ///< planar distance of the reference's first pose from the take-off marker
  bool origin_aligned = true;
  std::vector<MarkerRow> rows;  ///< markers ahead of the take-off, by chainage

  /// The last row that is reached and estimated (the accumulated error), or nullptr.
  const MarkerRow* last() const;
};

/// takeoff_id empty: the marker nearest to the reference's first position. Throws
/// core::Error naming markers_name when the take-off id is unknown or no marker lies
/// ahead of it, and naming est_name when the estimate does not overlap the reference.
MarkerTable buildMarkerTable(const core::Trajectory& ref, const core::Trajectory& est,
                             const std::vector<Marker>& markers, const std::string& takeoff_id,
                             const MarkerTableParams& params, const std::string& markers_name = "markers",
                             const std::string& est_name = "estimate");

}  // namespace adit::eval
