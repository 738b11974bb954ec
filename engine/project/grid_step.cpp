#include "engine/project/grid_step.hpp"

#include "engine/grid/grid_pipeline.hpp"

namespace adit::project {

Step makeGridStep() {
  Step s;
  s.name = "grid";
  s.title = "Grid map";
  s.description =
      "2D occupancy grid map from a log's 2D LiDARs and a trajectory (projected or flattened, or a baseline)";
  s.inputs = {{"log",
               {ArtifactKind::Log},
               true,
               "ROS1 bag with LaserScan topics (and /tf_static, joint states, odometry)",
               "LOG",
               ""},
              {"trajectory",
               {ArtifactKind::Trajectory},
               false,
               "3D trajectory (.tum .kitti), e.g. a SLAM run's optimised.tum (not needed by scan-matching)",
               "",
               ""},
              {"align-to",
               {ArtifactKind::Trajectory, ArtifactKind::RunFolder},
               false,
               "Bring the map into this trajectory's frame (or a simulator run folder's truth_<frame>.tum)",
               "",
               ""}};
  s.input("trajectory")->prefer = {"optimised.tum", "corrected.tum", "trajectory.tum", "odometry.tum"};
  s.outputs = {{"map.yaml", ArtifactKind::GridMap, "trinary map_server map", "mapping", ""},
               {"map_prob.yaml", ArtifactKind::GridMap, "the probability layer (scale mode)", "", ""},
               {"trajectory.tum", ArtifactKind::Trajectory, "the trajectory the map was built from", "", ""},
               {"grid.json", ArtifactKind::Other,
                "summary: method, beam placement (flat or tilted), frames, coverage, beams, timing", "", ""}};
  s.options = {
      {"--method",
       "method",
       "",
       "projected (default: beams through the full 3D pose), flattened (the paper's: the trajectory flattened), "
       "slice or scan-matching (baselines)",
       {"projected", "flattened", "slice", "scan-matching"},
       {}},
      {"--resolution", "mapping.resolution", "", "Cell size [m] (default 0.05)", {}, {}},
      {"--partial", "chain.min_coverage", "0", "Map the part of the log the trajectory covers, however small", {}, {}}};
  s.makeParams = [] { return std::make_unique<ParamsOf<grid::GridParams>>(); };
  s.run = [](const StepContext& c) {
    grid::GridInput input{c.inputs.get("log"), c.inputs.get("trajectory"), c.inputs.get("align-to"),
                          paramsAs<grid::GridParams>(c.params)};
    const grid::GridResult r = grid::runGrid(input, c.progress);
    grid::writeGridOutputs(r, input, c.out_dir);
    return StepReport{grid::gridSummaryText(r, input), {}, ""};
  };
  return s;
}

}  // namespace adit::project
