#pragma once
// Parameters of prior-map correction (the drone paper's Algorithm 1): the two map
// resolutions, the coarse and fine registration steps, and the acceptance test of a
// correction. Plain aggregates whose visit() lists every field once.

#include "engine/core/params.hpp"

namespace adit::correct {

struct StepParams {
  double voxel = 2.0;           ///< [m] map cell of this step's planes (and scan downsampling)
  double max_thickness = 0.15;  ///< [m] thicker cells have no plane
  double max_distance = 1.0;    ///< [m] correspondence distance (point to plane)
  int iterations = 8;
  double huber = 0.2;  ///< [m] robust kernel width

  template <class V>
  void visit(V& v) {
    v.field("voxel", voxel, {"m", "map cell and scan downsampling", 0.05, 10});
    v.field("max_thickness", max_thickness, {"m", "thickest cell that has a plane", 0.001, 5});
    v.field("max_distance", max_distance, {"m", "largest point-to-plane distance matched", 0.01, 20});
    v.field("iterations", iterations, {"", "Gauss-Newton iterations", 1, 100});
    v.field("huber", huber, {"m", "robust kernel width", 0.001, 10});
  }
};

struct AcceptParams {
  double min_inliers = 0.5;    ///< share of the scan's points matched within the fine distance
  double max_residual = 0.05;  ///< [m] RMS point-to-plane residual of the inliers
  double min_information =
      0.02;               ///< [m] a direction the scan places worse than this (1 sigma) keeps the old correction
  double max_jump = 1.0;  ///< [m] larger changes of the correction are refused
  /// A direction is observed only if its information is at least this share of the best
  /// observed direction's: rough or noisy walls tilt every cell's plane a little, which
  /// looks like (random, meaningless) information along a featureless roadway's axis.
  double min_conditioning = 0.02;

  template <class V>
  void visit(V& v) {
    v.field("min_inliers", min_inliers, {"", "share of matched points", 0, 1});
    v.field("max_residual", max_residual, {"m", "RMS residual of the matched points", 0.001, 5});
    v.field("min_information", min_information, {"m", "std above which a direction is unobserved", 0.001, 10});
    v.field("min_conditioning", min_conditioning, {"", "information share of an observed direction", 0, 1});
    v.field("max_jump", max_jump, {"m", "largest accepted change of the correction", 0.01, 100});
  }
};

struct RegistrationParams {
  StepParams coarse;  ///< heavy downsampling, wide correspondences
  /// 1 m cells: a survey cloud of 15 points/m^2 gives a cell face about 15 points (8 make a plane).
  StepParams fine{1.0, 0.08, 0.3, 10, 0.1};
  AcceptParams accept;

  template <class V>
  void visit(V& v) {
    visitGroup(v, "coarse", coarse, "coarse step");
    visitGroup(v, "fine", fine, "fine step");
    visitGroup(v, "accept", accept, "acceptance test");
  }
};

}  // namespace adit::correct
