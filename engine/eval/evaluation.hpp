#pragma once
// The trajectory evaluation step, as evo_ape / evo_rpe run it: associate the estimate
// with the reference by time stamps, align it (SE(3), Sim(3), origin or none), then
// compute APE (translation, rotation angle, full transformation) and RPE (translation,
// rotation angle) over a delta in frames or metres.

#include <string>
#include <vector>

#include "engine/core/params.hpp"
#include "engine/core/trajectory.hpp"
#include "engine/eval/alignment.hpp"
#include "engine/eval/association.hpp"
#include "engine/eval/trajectory_metrics.hpp"

namespace adit::eval {

struct EvalParams {
  std::string align = "se3";  ///< none | origin | se3 | sim3
  AssociationParams association;
  double rpe_delta = 1;                  ///< in rpe_unit
  std::string rpe_unit = "frames";       ///< frames | m
  bool rpe_pairs_from_reference = true;  ///< metres along the reference (evo's --pairs_from_reference)

  template <class V>
  void visit(V& v) {
    v.field("align", align,
            {"", "alignment of the estimate onto the reference", -1e300, 1e300, "none|origin|se3|sim3"});
    core::visitGroup(v, "association", association, "time stamp association");
    v.field("rpe_delta", rpe_delta, {"", "RPE pair spacing, in rpe_unit", 1e-9, 1e12});
    v.field("rpe_unit", rpe_unit, {"", "unit of rpe_delta", -1e300, 1e300, "frames|m"});
    v.field(
        "rpe_pairs_from_reference", rpe_pairs_from_reference,
        {"", "RPE pairs in metres measured along the reference (false: along the aligned estimate, evo's default)"});
  }
};

struct TrajectoryMetrics {
  std::size_t ref_poses = 0, est_poses = 0;  ///< poses in the inputs
  Association association;
  std::vector<core::Stamp> stamps;  ///< reference stamps of the associated pairs
  AlignMode align_mode = AlignMode::SE3;
  Similarity alignment;               ///< applied to the estimate
  std::vector<core::Pose3> ref, est;  ///< associated poses; est after alignment
  double ref_length_m = 0;            ///< path length of the associated reference poses
  MetricResult ape_translation, ape_rotation, ape_full;
  IdPairs rpe_pairs;
  MetricResult rpe_translation, rpe_rotation;
};

/// Names appear in error messages. Throws core::Error (naming the estimate) on bad
/// parameters, trajectories that do not overlap, too few pairs, a degenerate alignment
/// or an RPE delta that leaves no pair.
TrajectoryMetrics evaluateTrajectories(const core::Trajectory& ref, const core::Trajectory& est,
                                       const EvalParams& params, const std::string& ref_name = "reference",
                                       const std::string& est_name = "estimate");

}  // namespace adit::eval
