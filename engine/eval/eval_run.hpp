#pragma once
// The eval step's driver: reads the reference (a trajectory, or a simulator run folder with
// its ground truth and markers) and the estimate (a trajectory, or a SLAM output folder),
// evaluates APE / RPE, the distance-marker tables when there are markers, and a 3D map
// against the true surface when one is given. eval_report.hpp writes the result.

#include <string>

#include "engine/eval/eval_report.hpp"

namespace adit::eval {

/// EvalParams and the choices of the tables and the report.
struct EvalRunParams {
  EvalParams eval;
  std::string marker_align = "origin";  ///< origin | none
  bool per_pose = false;
  template <class V>
  void visit(V& v) {
    eval.visit(v);
    v.field("marker_align", marker_align,
            {"", "marker table: origin places the estimate's first pose on the reference; none takes it as it is",
             -1e300, 1e300, "origin|none"});
    v.field("per_pose", per_pose, {"", "also write the per-pose errors to eval.json"});
  }
};

struct EvalInput {
  std::string ref, est;     ///< files or folders (see above)
  std::string markers;      ///< "": the reference folder's manifest, if any
  std::string takeoff;      ///< take-off marker id, "": the nearest to the reference's start
  std::string map;          ///< a 3D map in the estimate's frame to measure, or ""
  std::string truth_cloud;  ///< the true surface for `map`; "": the run folder's world_truth.pcd
  EvalRunParams params;
};

/// Throws core::Error naming the input for what it cannot use.
EvalReport runEval(const EvalInput& in);

/// "reference R (N poses), estimate E (M poses)" and reportSummary's lines.
std::string evalSummaryText(const EvalReport& r);

}  // namespace adit::eval
