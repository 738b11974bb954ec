#pragma once
// Parameters of prior-map correction (the drone paper's Algorithm 1): the two map
// resolutions, the coarse and fine registration steps, and the acceptance test of a
// correction. Plain aggregates whose visit() lists every field once.

#include "engine/core/params.hpp"
#include "engine/lio/lio_params.hpp"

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

/// The coarse step: a step that moves only the directions with at least min_conditioning of
/// their block's best information (a slide of metres along a roadway would leak centimetres
/// into the directions the fine step keeps). 0: every direction moves, as the start search's
/// refinement needs (its candidates lie metres apart along the roadway).
struct CoarseStepParams : StepParams {
  double min_conditioning = 0.02;

  template <class V>
  void visit(V& v) {
    StepParams::visit(v);
    v.field("min_conditioning", min_conditioning, {"", "information share of a direction the step moves", 0, 1});
  }
};

/// The fine step: a step whose planes are the map cells' only (voxel), or that ends with
/// planes fitted to each scan point's nearest survey points (knn, see survey_points.hpp):
/// on the arched section they tell the steel sets from the lagging (docs/benchmarks.md).
struct FineStepParams : StepParams {
  FineStepParams() : StepParams{1.0, 0.08, 0.3, 10, 0.1} {}
  std::string planes = "knn";
  int plane_neighbours = 8;       ///< knn: survey points per plane
  double plane_radius = 0.3;      ///< [m] knn: farthest survey point of a plane
  double plane_thickness = 0.02;  ///< [m] knn: thickest neighbourhood that makes a plane (survey noise: 1 cm)

  template <class V>
  void visit(V& v) {
    StepParams::visit(v);
    v.field("planes", planes, {"", "where a point's plane comes from", -1e300, 1e300, "voxel|knn"});
    v.field("plane_neighbours", plane_neighbours, {"", "knn planes: survey points per plane", 3, 16});
    v.field("plane_radius", plane_radius, {"m", "knn planes: farthest survey point", 0.05, 5});
    v.field("plane_thickness", plane_thickness, {"m", "knn planes: thickest neighbourhood", 0.001, 1});
  }
};

struct AcceptParams {
  double min_inliers = 0.5;    ///< share of the scan's points matched within the fine distance
  double max_residual = 0.10;  ///< [m] RMS point-to-plane residual of the inliers (sensor + survey noise: 3-7 cm)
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
  CoarseStepParams coarse;  ///< heavy downsampling, wide correspondences
  /// 1 m cells: a survey cloud of 15 points/m^2 gives a cell face about 15 points (8 make a plane).
  FineStepParams fine;
  AcceptParams accept;

  template <class V>
  void visit(V& v) {
    visitGroup(v, "coarse", coarse, "coarse step");
    visitGroup(v, "fine", fine, "fine step");
    visitGroup(v, "accept", accept, "acceptance test");
  }
};

/// The automatic initial alignment: candidate poses along the map, scored coarse to fine.
struct SearchParams {
  double spacing = 2.0;                      ///< [m] between candidate positions (columns of the map)
  int yaw_steps = 36;                        ///< candidate headings over 360 deg
  std::vector<double> heights = {0.3, 1.5};  ///< [m] candidate heights above the column's floor
  int sample_points = 300;                   ///< scan points that score a candidate
  int refine = 64;                           ///< best candidates (a few per place) refined by registration
  double marker_radius = 3.0;                ///< [m] search radius around a marker given as the start
  double distinct = 3.0;                     ///< [m] candidates closer than this are the same place
  /// The best candidate must beat every distinct other by this share of its score, or the
  /// start is ambiguous (a repetitive roadway) and the search refuses.
  double min_margin = 0.02;
  double min_score = 0.6;  ///< share of the scan matching the map at the best candidate
  /// [m] the search waits until the odometry has flown this far and matches the odometry's
  /// map of it (one scan of a roadway fits almost anywhere along it; a stretch with its bends
  /// and cross-cuts does not). 0: the first scan.
  double submap_distance = 30.0;
  double submap_voxel = 0.5;  ///< [m] downsampling of that submap
  /// The refinement's accept.min_conditioning. 30 m of roadway hold far more information
  /// across and up than one scan, so the end wall seen from M0 holds only ~2 % of it along
  /// the roadway, against < 0.5 % for a plain stretch (take-off at M200): 1 % tells them apart.
  double min_conditioning = 0.01;

  template <class V>
  void visit(V& v) {
    v.field("spacing", spacing, {"m", "spacing of candidate positions", 0.25, 50});
    v.field("yaw_steps", yaw_steps, {"", "candidate headings over 360 deg", 1, 360});
    v.field("heights", heights, {"m", "candidate heights above the floor"});
    v.field("sample_points", sample_points, {"", "scan points scoring a candidate", 20, 100000});
    v.field("refine", refine, {"", "best candidates refined by registration", 1, 1000});
    v.field("marker_radius", marker_radius, {"m", "search radius around a start marker", 0.1, 100});
    v.field("distinct", distinct, {"m", "distance at which candidates are different places", 0.1, 100});
    v.field("min_margin", min_margin, {"", "score share the best must lead the next distinct place by", 0, 1});
    v.field("min_score", min_score, {"", "share of the scan the best candidate must match", 0, 1});
    v.field("submap_distance", submap_distance,
            {"m", "odometry travel matched by the search (0: first scan)", 0, 1000});
    v.field("submap_voxel", submap_voxel, {"m", "downsampling of the searched submap", 0.05, 5});
    v.field("min_conditioning", min_conditioning,
            {"", "information share of an observed direction in the refinement", 0, 1});
  }
};

/// `adit correct`: the odometry, the registration, how often it runs and the start search.
struct CorrectParams {
  lio::OdometryParams odometry;
  RegistrationParams registration;
  SearchParams search;
  /// [Hz] corrections per second of log time (the paper: 0.05); 0 = every scan,
  /// synchronously (offline runs).
  double rate_hz = 1.0;
  /// replay: a correction lands at the first scan after its computation time has passed in
  /// log time (what a vehicle would have seen); immediate: at the next scan whatever it took.
  std::string clock = "replay";
  /// [m] a correction refused only for its size (accept.max_jump) is taken when the next one
  /// proposes the same pose within this distance: after a long featureless stretch the
  /// odometry may have drifted farther than max_jump, and two agreeing registrations are not
  /// a fluke. 0: never.
  double confirm_distance = 0.2;
  /// Read and write the map's index cache next to it (map_index_cache.hpp).
  bool map_cache = true;

  template <class V>
  void visit(V& v) {
    visitGroup(v, "odometry", odometry, "LiDAR-inertial odometry");
    visitGroup(v, "registration", registration, "registration to the global map");
    visitGroup(v, "search", search, "initial alignment search");
    v.field("rate_hz", rate_hz, {"Hz", "correction rate (0: every scan)", 0, 100});
    v.field("clock", clock, {"", "when a correction lands", -1e300, 1e300, "replay|immediate"});
    v.field("confirm_distance", confirm_distance,
            {"m", "agreement of two consecutive too-large corrections that makes them accepted (0: never)", 0, 10});
    v.field("map_cache", map_cache, {"", "read and write the map index cache next to the map"});
  }
};

}  // namespace adit::correct
