#include "engine/project/grid_step.hpp"

#include "engine/grid/grid_pipeline.hpp"

namespace adit::project {

Step makeGridStep() {
  Step s;
  s.name = "grid";
  s.title = "Grid map";
  s.description = "2D occupancy grid from the 2D LiDARs with the flattened 3D trajectory (or a baseline)";
  s.inputs = {{"log", ArtifactKind::Log, "ROS1 bag with LaserScan topics"},
              {"trajectory", ArtifactKind::Trajectory, "3D trajectory, e.g. a SLAM run's optimised.tum"}};
  s.makeParams = [] { return std::make_unique<ParamsOf<grid::GridParams>>(); };
  s.run = [](const StepParams& params, const std::vector<std::string>& inputs, const std::string& outDir,
             core::Progress& progress) {
    const auto& p = dynamic_cast<const ParamsOf<grid::GridParams>&>(params);
    grid::runGrid({inputs.at(0), inputs.at(1), ""}, p.value, outDir, progress);
  };
  return s;
}

}  // namespace adit::project
