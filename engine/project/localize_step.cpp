#include "engine/project/localize_step.hpp"

#include "engine/amcl/localize_pipeline.hpp"

namespace adit::project {

Step makeLocalizeStep() {
  Step s;
  s.name = "localize";
  s.title = "Localization replay";
  s.description =
      "AMCL on a grid map with the log's 2D LiDARs and wheel odometry (initial pose: filter.initial_pose, "
      "empty for global localization)";
  s.inputs = {{"log", ArtifactKind::Log, "ROS1 bag with LaserScan topics and wheel odometry"},
              {"map", ArtifactKind::GridMap, "map_server map, e.g. a grid run's map.yaml"}};
  s.makeParams = [] { return std::make_unique<ParamsOf<amcl::AmclParams>>(); };
  s.run = [](const StepParams& params, const std::vector<std::string>& inputs, const std::string& outDir,
             core::Progress& progress) {
    const auto& p = dynamic_cast<const ParamsOf<amcl::AmclParams>&>(params);
    amcl::runLocalize({inputs.at(0), inputs.at(1), "", ""}, p.value, outDir, progress);
  };
  return s;
}

}  // namespace adit::project
