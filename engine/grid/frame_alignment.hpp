#pragma once
// Bringing a trajectory (and so the map built from it) into a reference frame: the
// planar rigid transform that best maps the trajectory's flattened positions onto a
// reference trajectory's at the same times (least squares, Umeyama without scale), as evo
// aligns before APE. Used to compare maps from SLAM frames with a simulator's truth map.

#include <string>

#include "engine/core/pose.hpp"
#include "engine/core/trajectory.hpp"

namespace adit::grid {

struct PlanarAlignment {
  core::Pose2 ref_from_est;  ///< maps the estimate's frame into the reference's
  std::size_t pairs = 0;
  double rmse = 0;  ///< [m] of the aligned planar positions
};

/// Pairs poses of `est` with the reference interpolated at their stamps. Throws core::Error
/// naming `refName` if fewer than 3 stamps overlap.
PlanarAlignment alignPlanar(const core::Trajectory& est, const core::Trajectory& ref, const std::string& refName);

/// Applies a planar transform (rotation about z, translation in x, y) to every pose.
core::Trajectory transformed(const core::Trajectory& t, const core::Pose2& A);

}  // namespace adit::grid
