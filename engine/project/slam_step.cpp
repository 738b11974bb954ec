#include "engine/project/slam_step.hpp"

#include "engine/lio/slam.hpp"

namespace adit::project {

Step makeSlamStep() {
  Step s;
  s.name = "slam";
  s.title = "SLAM";
  s.description = "LiDAR-inertial odometry with loop closure: trajectories, 3D map and per-scan report";
  s.inputs = {{"log", ArtifactKind::Log, "ROS1 bag with a PointCloud2 topic (and an Imu topic)"}};
  s.makeParams = [] { return std::make_unique<ParamsOf<lio::SlamParams>>(); };
  s.run = [](const StepParams& params, const std::vector<std::string>& inputs, const std::string& outDir,
             core::Progress& progress) {
    const auto& p = dynamic_cast<const ParamsOf<lio::SlamParams>&>(params);
    lio::runSlam(inputs.at(0), p.value, outDir, progress);
  };
  return s;
}

}  // namespace adit::project
