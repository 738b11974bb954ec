#pragma once
// One correction of Algorithm 1 (drone paper): a scan registered to the global map in two
// steps, coarse (2 m planes, wide correspondences) then fine (1 m planes, narrow), each
// Gauss-Newton point-to-plane with a Huber kernel, starting from the predicted global pose.
// Degeneracy-aware: the fine step's information is eigen-analysed per block (translation
// with rotation marginalised, and the reverse; rotations over a 10 m lever); directions the
// scan places worse than accept.min_information, or with less than accept.min_conditioning
// of their block's best information, are not moved at all, so along a featureless or repetitive
// roadway the correction keeps the prediction instead of the registration's guess. The coarse
// step moves only the well-conditioned directions too. With registration.fine.planes: knn the
// fine step ends with planes through each point's nearest survey points (survey_points.hpp).
// Then the acceptance test: matched share, RMS residual, size of the change, and at least one
// observed direction; a rejection says which test failed, with the numbers.

#include <string>
#include <vector>

#include "engine/core/pose.hpp"
#include "engine/correct/map_index.hpp"

namespace adit::correct {

struct RegistrationResult {
  core::Pose3 pose = core::Pose3::Identity();      ///< the refined global pose (the initial one if rejected)
  core::Pose3 proposed = core::Pose3::Identity();  ///< the refined pose whether accepted or not
  bool accepted = false;
  std::string reason;  ///< why it was rejected ("" when accepted)
  std::string test;    ///< the failed test: observability | inliers | residual | jump ("" when accepted)
  double inlier_share = 0;
  double rms_residual = 0;          ///< [m] of the fine step's inliers
  int unobserved = 0;               ///< directions kept from the prediction (of 6)
  int unobserved_translations = 0;  ///< of them, translations (of 3)
  double weakest_std = 0;           ///< [m] how well the scan places its least observed direction
  Eigen::Vector3d weakest_direction = Eigen::Vector3d::Zero();  ///< its translation part (map frame)
  double jump = 0;                                              ///< [m] translation change from the initial pose
  std::size_t points = 0;                                       ///< scan points used by the fine step
};

/// `scan`: deskewed points in the body frame; `initial`: predicted map <- body.
RegistrationResult registerScan(const MapIndex& map, const std::vector<Eigen::Vector3d>& scan,
                                const core::Pose3& initial, const RegistrationParams& p);

}  // namespace adit::correct
