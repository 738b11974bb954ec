#include "engine/lio/slam.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/percentile.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/io/trajectory_file.hpp"
#include "engine/lio/log_odometry.hpp"
#include "engine/lio/loop_closure.hpp"
#include "engine/lio/odometry.hpp"
#include "engine/lio/pose_graph.hpp"
#include "engine/lio/voxel_map.hpp"

namespace adit::lio {
namespace fs = std::filesystem;
namespace {

double peakRssMb() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

// Scan poses corrected by the keyframe corrections: each pose takes the correction of the
// keyframes around it, interpolated by time.
core::Trajectory corrected(const core::Trajectory& odo, const std::vector<Keyframe>& kf,
                           const std::vector<core::Pose3>& optimisedImu, const core::Pose3& imuBase) {
  if (kf.empty()) return odo;
  std::vector<core::Pose3> corr(kf.size());
  for (std::size_t i = 0; i < kf.size(); ++i) corr[i] = optimisedImu[i] * kf[i].pose.inverse();
  core::Trajectory out;
  std::size_t k = 0;
  for (const auto& sp : odo.poses()) {
    while (k + 1 < kf.size() && kf[k + 1].stamp <= sp.stamp) ++k;
    core::Pose3 c = corr[k];
    if (k + 1 < kf.size() && sp.stamp > kf[k].stamp) {
      const double f = (sp.stamp - kf[k].stamp).seconds() / (kf[k + 1].stamp - kf[k].stamp).seconds();
      c = core::interpolate(corr[k], corr[k + 1], std::clamp(f, 0.0, 1.0));
    }
    const core::Pose3 imu = sp.pose * imuBase.inverse();
    out.push_back({sp.stamp, c * imu * imuBase});
  }
  return out;
}

}  // namespace

SlamSummary runSlam(const std::string& logPath, const SlamParams& params, const std::string& outDir,
                    core::Progress& progress) {
  const OdometryParams& op = params.odometry;
  LogOdometry run(logPath, op);
  const std::string& lidarTopic = run.lidarTopic();
  const std::string& imuTopic = run.imuTopic();
  const Extrinsics& ex = run.extrinsics();
  fs::create_directories(outDir);

  SlamSummary summary;
  std::vector<double> times;
  std::vector<Keyframe> keyframes;
  std::ostringstream csv;
  csv << "stamp,time_ms,raw_points,used_points,iterations,matched,rms_residual,degenerate,degenerate_translation,"
         "degenerate_rotation,translation_std,rotation_std_deg,weak_x,weak_y,weak_z\n";
  nlohmann::json degenerate = nlohmann::json::array();
  core::Stamp degStart;
  bool inDegenerate = false;
  double path = 0;
  core::Pose3 lastKf = core::Pose3::Identity();

  progress.begin("LiDAR-inertial odometry", static_cast<std::int64_t>(run.scanCount()), "scans");
  run.run(progress, [&](const ScanResult& scanResult, const Odometry& odo) {
    const ScanResult* r = &scanResult;
    if (!summary.odometry.empty())
      path += (r->base_pose.translation() - summary.odometry.poses().back().pose.translation()).norm();
    summary.odometry.push_back({r->stamp, r->base_pose});
    ++summary.scans;
    times.push_back(r->time_ms);
    const auto& u = r->update;
    csv << core::formatSeconds(r->stamp, 6) << ',' << r->time_ms << ',' << r->raw_points << ',' << r->used_points << ','
        << u.iterations << ',' << u.matched << ',' << u.rms_residual << ',' << (u.degenerate ? 1 : 0) << ','
        << u.degenerate_translation << ',' << u.degenerate_rotation << ',' << u.translation_std << ',' << u.rotation_std
        << ',' << u.weakest_translation.x() << ',' << u.weakest_translation.y() << ',' << u.weakest_translation.z()
        << '\n';
    if (u.degenerate) ++summary.degenerate_scans;
    if (u.degenerate && !inDegenerate) degStart = r->stamp;
    if (!u.degenerate && inDegenerate)
      degenerate.push_back({{"start", degStart.seconds()},
                            {"end", r->stamp.seconds()},
                            {"duration_s", (r->stamp - degStart).seconds()}});
    inDegenerate = u.degenerate;
    const core::Pose3 delta = lastKf.inverse() * r->imu_pose;
    if (keyframes.empty() || delta.translation().norm() > params.loop_closure.keyframe_distance ||
        Eigen::AngleAxisd(delta.linear()).angle() > params.loop_closure.keyframe_angle_deg * M_PI / 180) {
      keyframes.push_back({r->stamp, r->imu_pose, odo.lastScan(), path});
      lastKf = r->imu_pose;
    }
  });
  if (inDegenerate)
    degenerate.push_back({{"start", degStart.seconds()},
                          {"end", summary.odometry.endTime().seconds()},
                          {"duration_s", (summary.odometry.endTime() - degStart).seconds()}});
  if (summary.odometry.size() < 2) throw core::Error(logPath, "", "odometry produced fewer than two poses");

  // Loop closure over the keyframes and the pose graph.
  progress.begin("loop closure", static_cast<std::int64_t>(keyframes.size()), "keyframes");
  std::vector<core::Pose3> kfPoses;
  for (const auto& k : keyframes) kfPoses.push_back(k.pose);
  LoopSearchReport loopReport;
  std::vector<LoopClosure> loops;
  PoseGraphReport graph;
  if (params.loop_closure.enabled && keyframes.size() > 2) {
    loops = findLoops(keyframes, params.loop_closure, loopReport);
    if (!loops.empty()) {
      std::vector<PoseEdge> edges;
      for (std::size_t i = 1; i < keyframes.size(); ++i)
        edges.push_back({i - 1, i, kfPoses[i - 1].inverse() * kfPoses[i], 0.02, 0.002, false});
      for (const auto& l : loops)
        edges.push_back(
            {l.from, l.to, l.relative, params.loop_closure.loop_sigma, params.loop_closure.loop_sigma / 10, true});
      graph = optimisePoseGraph(kfPoses, edges);
    }
  }
  summary.optimised = corrected(summary.odometry, keyframes, kfPoses, ex.imu_base);
  summary.keyframes = keyframes.size();
  summary.loops = loops.size();

  // The 3D map from the optimised keyframes.
  progress.begin("writing the map");
  std::vector<Eigen::Vector3d> world;
  for (std::size_t i = 0; i < keyframes.size(); ++i)
    for (const auto& p : keyframes[i].points) world.push_back(kfPoses[i] * p);
  const std::vector<Eigen::Vector3d> mapPoints = voxelDownsample(world, params.map_output_voxel);
  core::PointCloud cloud;
  cloud.points.reserve(mapPoints.size());
  for (const auto& p : mapPoints) cloud.points.push_back(p.cast<float>());
  io::writePointCloud(outDir + "/map.pcd", cloud);
  io::writeTum(outDir + "/odometry.tum", summary.odometry);
  io::writeTum(outDir + "/optimised.tum", summary.optimised);
  core::writeFileAtomic(outDir + "/scans.csv", csv.str());

  const Odometry& odo = run.odometry();
  const SkipCounts& sk = odo.skipped();
  summary.skipped = sk.before_init + sk.time_backwards + sk.too_few_points;
  summary.median_ms = core::percentile(times, 0.5);
  summary.p95_ms = core::percentile(times, 0.95);
  summary.peak_rss_mb = peakRssMb();
  summary.length_m = summary.odometry.length();
  nlohmann::json j;
  j["log"] = logPath;
  j["topics"] = {{"lidar", lidarTopic}, {"imu", imuTopic}};
  j["frames"] = {{"lidar", ex.lidar_frame}, {"imu", ex.imu_frame}, {"base", ex.base_frame}};
  j["mode"] = op.use_imu ? "lidar-inertial" : "lidar-only";
  j["scans"] = {{"processed", summary.scans},
                {"skipped_before_init", sk.before_init},
                {"skipped_time_backwards", sk.time_backwards},
                {"skipped_too_few_points", sk.too_few_points},
                {"imu_gaps", sk.imu_gaps},
                {"imu_samples_out_of_order", sk.imu_backwards},
                {"degenerate", summary.degenerate_scans}};
  j["degenerate_intervals"] = degenerate;
  j["timing_ms"] = {{"median", summary.median_ms}, {"p95", summary.p95_ms}, {"max", core::percentile(times, 1.0)}};
  j["loop_closure"] = {{"keyframes", keyframes.size()},        {"candidates", loopReport.candidates},
                       {"accepted", loopReport.accepted},      {"rejected", loopReport.rejected},
                       {"graph_iterations", graph.iterations}, {"initial_cost", graph.initial_cost},
                       {"final_cost", graph.final_cost}};
  for (const auto& l : loops)
    j["loops"].push_back({{"from", keyframes[l.from].stamp.seconds()},
                          {"to", keyframes[l.to].stamp.seconds()},
                          {"fitness_m", l.fitness},
                          {"inlier_ratio", l.inlier_ratio}});
  j["map"] = {{"points", cloud.size()}, {"voxel_m", params.map_output_voxel}, {"local_map_cells", odo.map().size()}};
  j["length_m"] = summary.length_m;
  j["peak_rss_mb"] = summary.peak_rss_mb;
  core::writeFileAtomic(outDir + "/slam.json", j.dump(2) + "\n");
  progress.finish();
  return summary;
}

}  // namespace adit::lio
