#include "engine/project/eval_step.hpp"

#include <stdexcept>

#include "engine/eval/eval_run.hpp"

namespace adit::project {
namespace {

std::string rpePairsValue(const std::string& v) { return v == "reference" ? "true" : "false"; }

}  // namespace

Step makeEvalStep() {
  Step s;
  s.name = "eval";
  s.title = "Evaluate a trajectory";
  s.description = "Evaluate an estimated trajectory against a reference (APE, RPE, distance markers, 3D map)";
  s.inputs = {{"ref",
               {ArtifactKind::Trajectory, ArtifactKind::RunFolder},
               true,
               "Reference trajectory (.tum .txt .kitti) or a simulator run folder",
               "",
               ""},
              {"est",
               {ArtifactKind::Trajectory, ArtifactKind::Other},
               true,
               "Estimated trajectory (.tum .txt .kitti) or an `adit slam` output folder",
               "",
               ""},
              {"markers",
               {ArtifactKind::Manifest, ArtifactKind::Other},
               false,
               "Distance markers: a simulation manifest.json or a CSV (id,distance_m,x,y,z)",
               "",
               ""},
              {"takeoff",
               {},
               false,
               "Marker the flight takes off at (default: the nearest to the reference's start)",
               "",
               "marker id, e.g. M200"},
              {"map",
               {ArtifactKind::Cloud},
               false,
               "Also measure this 3D map (e.g. slam/map.pcd) against the true surface",
               "",
               ""},
              {"truth-cloud",
               {ArtifactKind::Cloud},
               false,
               "True surface cloud for map (default: the run folder's world_truth.pcd)",
               "",
               ""}};
  s.input("est")->prefer = {"optimised.tum", "corrected.tum", "poses.tum", "odometry.tum"};
  s.outputs = {{"eval.json", ArtifactKind::Other, "every statistic, the alignment, the marker tables", "", ""},
               {"eval.md", ArtifactKind::Other, "the tables for people", "", ""}};
  s.options = {{"--align",
                "align",
                "",
                "Alignment of the estimate onto the reference for APE/RPE",
                {"se3", "sim3", "none", "origin"},
                {}},
               {"--max-diff", "association.max_diff", "", "Largest stamp difference of an associated pair [s]", {}, {}},
               {"--offset", "association.offset", "", "Added to the estimate's stamps before association [s]", {}, {}},
               {"--rpe-delta", "rpe_delta", "", "RPE pair spacing, in --rpe-unit", {}, {}},
               {"--rpe-unit", "rpe_unit", "", "Unit of --rpe-delta", {"frames", "m"}, {}},
               {"--rpe-pairs",
                "rpe_pairs_from_reference",
                "",
                "Metres of RPE pairs measured along the reference or the estimate",
                {"reference", "estimate"},
                rpePairsValue},
               {"--marker-align",
                "marker_align",
                "",
                "Marker table: origin places the estimate's first pose on the reference; none takes it as it is",
                {"origin", "none"},
                {}},
               {"--per-pose", "per_pose", "true", "Also write the per-pose errors to eval.json", {}, {}}};
  s.makeParams = [] { return std::make_unique<ParamsOf<eval::EvalRunParams>>(); };
  s.run = [](const StepContext& c) {
    const StepInputs& in = c.inputs;
    const eval::EvalInput input{in.get("ref"),
                                in.get("est"),
                                in.get("markers"),
                                in.get("takeoff"),
                                in.get("map"),
                                in.get("truth-cloud"),
                                paramsAs<eval::EvalRunParams>(c.params)};
    const eval::EvalReport r = eval::runEval(input);
    eval::writeReports(c.out_dir, r, {input.params.per_pose});
    return StepReport{eval::evalSummaryText(r), {}, ""};
  };
  return s;
}

}  // namespace adit::project
