#include "engine/project/correct_step.hpp"

#include "engine/correct/correct_run.hpp"

namespace adit::project {

Step makeCorrectStep() {
  Step s;
  s.name = "correct";
  s.title = "Prior-map correction";
  s.description =
      "LiDAR-inertial odometry corrected against a global point-cloud map every 1/rate_hz s (the start found "
      "by searching the map)";
  s.inputs = {{"log", ArtifactKind::Log, "ROS1 bag with a PointCloud2 topic, an Imu topic and /tf_static"},
              {"map", ArtifactKind::Cloud, "global (survey) map, .pcd or .ply in metres"}};
  s.makeParams = [] { return std::make_unique<ParamsOf<correct::CorrectParams>>(); };
  s.run = [](const StepParams& params, const std::vector<std::string>& inputs, const std::string& outDir,
             core::Progress& progress) {
    const auto& p = dynamic_cast<const ParamsOf<correct::CorrectParams>&>(params);
    correct::runCorrection(inputs.at(0), inputs.at(1), p.value, correct::InitialGuess{}, outDir, progress);
  };
  return s;
}

}  // namespace adit::project
