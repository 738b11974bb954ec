#pragma once
// The iterated error-state Kalman update of FAST-LIO2: point-to-plane residuals of the
// scan's points against planes fitted to their 5 nearest map points, relinearised for a
// few iterations. Degeneracy-aware: directions along which the scan alone would place the
// vehicle worse than a set standard deviation (the axis of a featureless roadway) are
// found by eigen-analysis of the measurement information and left to the IMU prediction
// instead of to noise fitting.

#include <vector>

#include "engine/lio/lio_params.hpp"
#include "engine/lio/lio_state.hpp"
#include "engine/lio/plane_map.hpp"
#include "engine/lio/voxel_map.hpp"

namespace adit::lio {

struct UpdateReport {
  int iterations = 0;
  int matched = 0;          ///< points with a valid plane in the last iteration
  double rms_residual = 0;  ///< [m]
  bool degenerate = false;
  int degenerate_translation = 0;  ///< number of degenerate translation directions
  int degenerate_rotation = 0;
  Eigen::Vector3d weakest_translation = Eigen::Vector3d::Zero();  ///< world direction of least information
  double translation_std = 0;  ///< [m] what this scan alone tells along that direction (1 sigma)
  double rotation_std = 0;     ///< [deg] the same for the least determined rotation
};

/// `points` are deskewed points in the IMU frame at the state's time. `prior` is the
/// propagated state (with its covariance); returns the updated state. With `planes` each
/// point is compared with the plane of its voxel, otherwise with a plane fitted to its
/// nearest points in `map` (FAST-LIO2).
LioState planeUpdate(const LioState& prior, const std::vector<Eigen::Vector3d>& points, const VoxelMap& map,
                     const PlaneMap* planes, const OdometryParams& params, UpdateReport& report);

}  // namespace adit::lio
