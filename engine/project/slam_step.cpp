#include "engine/project/slam_step.hpp"

#include "engine/lio/slam.hpp"

namespace adit::project {

Step makeSlamStep() {
  Step s;
  s.name = "slam";
  s.title = "SLAM";
  s.description = "LiDAR-inertial odometry with loop closure over a ROS1 bag: trajectories, 3D map and per-scan report";
  s.inputs = {{"log", {ArtifactKind::Log}, true, "ROS1 bag with a PointCloud2 topic (and an Imu topic)", "LOG", ""}};
  s.outputs = {{"optimised.tum", ArtifactKind::Trajectory, "poses of the base frame after loop closure", "", ""},
               {"odometry.tum", ArtifactKind::Trajectory, "the same, odometry only", "", ""},
               {"map.pcd", ArtifactKind::Cloud, "the 3D map from the optimised keyframes", "mapping", ""},
               {"slam.json", ArtifactKind::Other, "summary: topics, frames, timing, loops, degeneracy", "", ""},
               {"scans.csv", ArtifactKind::Other, "per scan: time, points, iterations, residual, degeneracy", "", ""}};
  s.options = {{"--no-imu", "odometry.use_imu", "false", "LiDAR-only odometry (constant-velocity prediction)", {}, {}},
               {"--no-loops", "loop_closure.enabled", "false", "Disable loop closure", {}, {}}};
  s.makeParams = [] { return std::make_unique<ParamsOf<lio::SlamParams>>(); };
  s.run = [](const StepContext& c) {
    const lio::SlamResult r = lio::runSlam({c.inputs.get("log"), paramsAs<lio::SlamParams>(c.params)}, c.progress);
    lio::writeSlamOutputs(r, c.out_dir);
    return StepReport{lio::slamSummaryText(r), {}, ""};
  };
  return s;
}

}  // namespace adit::project
