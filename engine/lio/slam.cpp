#include "engine/lio/slam.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/core/angles.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/percentile.hpp"
#include "engine/core/report_header.hpp"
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

std::string startRevisionText(const SlamResult& r) {
  const LogOdometry::StartRevision& s = r.start_revision;
  if (!s.poses) return "";
  return fmt::format(
      "; the first {} poses revised against the map of the run from {:.1f} s after the motion began (turned "
      "{:.3f} deg)",
      s.poses, r.input.params.odometry.start_anchor, s.turn_deg);
}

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

std::size_t SlamResult::degenerateScans() const {
  return static_cast<std::size_t>(
      std::count_if(scans.begin(), scans.end(), [](const ScanRow& r) { return r.update.degenerate; }));
}

double SlamResult::medianMs() const {
  std::vector<double> t;
  for (const ScanRow& r : scans) t.push_back(r.time_ms);
  return core::percentile(t, 0.5);
}

double SlamResult::p95Ms() const {
  std::vector<double> t;
  for (const ScanRow& r : scans) t.push_back(r.time_ms);
  return core::percentile(t, 0.95);
}

SlamResult runSlam(const SlamInput& in, core::Progress& progress) {
  const SlamParams& params = in.params;
  const OdometryParams& op = params.odometry;
  LogOdometry run(in.log, op);
  const Extrinsics& ex = run.extrinsics();

  SlamResult result;
  result.input = in;
  result.lidar_topic = run.lidarTopic();
  result.imu_topic = run.imuTopic();
  result.lidar_frame = ex.lidar_frame;
  result.imu_frame = ex.imu_frame;
  result.base_frame = ex.base_frame;
  std::vector<Keyframe> keyframes;
  core::Stamp degStart;
  bool inDegenerate = false;
  double path = 0;
  core::Pose3 lastKf = core::Pose3::Identity();

  {
    core::Progress::Stage stage(progress, 0.85, "LiDAR-inertial odometry");
    progress.begin("LiDAR-inertial odometry", static_cast<std::int64_t>(run.scanCount()), "scans");
    run.run(progress, [&](const ScanResult& r, const LogOdometry::ScanPoints& scan) {
      if (!result.odometry.empty())
        path += (r.base_pose.translation() - result.odometry.poses().back().pose.translation()).norm();
      result.odometry.push_back({r.stamp, r.base_pose});
      result.scans.push_back({r.stamp, r.time_ms, r.raw_points, r.used_points, r.update});
      const bool degenerate = r.update.degenerate;
      if (degenerate && !inDegenerate) degStart = r.stamp;
      if (!degenerate && inDegenerate) result.degenerate.push_back({degStart, r.stamp});
      inDegenerate = degenerate;
      const core::Pose3 delta = lastKf.inverse() * r.imu_pose;
      if (keyframes.empty() || delta.translation().norm() > params.loop_closure.keyframe_distance ||
          Eigen::AngleAxisd(delta.linear()).angle() > core::deg2rad(params.loop_closure.keyframe_angle_deg)) {
        keyframes.push_back({r.stamp, r.imu_pose, scan, path});
        lastKf = r.imu_pose;
      }
    });
  }
  if (inDegenerate) result.degenerate.push_back({degStart, result.odometry.endTime()});
  if (result.odometry.size() < 2) throw core::Error(in.log, "", "odometry produced fewer than two poses");

  // Loop closure over the keyframes and the pose graph.
  std::vector<core::Pose3> kfPoses;
  for (const auto& k : keyframes) kfPoses.push_back(k.pose);
  {
    core::Progress::Stage stage(progress, 0.10, "loop closure");
    if (params.loop_closure.enabled && keyframes.size() > 2) {
      result.loops = findLoops(keyframes, params.loop_closure, result.loop_search, &progress);
      if (!result.loops.empty()) {
        progress.setMessage("pose graph");
        std::vector<PoseEdge> edges;
        for (std::size_t i = 1; i < keyframes.size(); ++i)
          edges.push_back({i - 1, i, kfPoses[i - 1].inverse() * kfPoses[i], 0.02, 0.002, false});
        for (const auto& l : result.loops)
          edges.push_back(
              {l.from, l.to, l.relative, params.loop_closure.loop_sigma, params.loop_closure.loop_sigma / 10, true});
        result.graph = optimisePoseGraph(kfPoses, edges);
      }
    }
  }
  for (const auto& l : result.loops) {
    result.loop_from.push_back(keyframes[l.from].stamp);
    result.loop_to.push_back(keyframes[l.to].stamp);
  }
  result.optimised = corrected(result.odometry, keyframes, kfPoses, ex.imu_base);
  result.keyframes = keyframes.size();

  // The 3D map from the optimised keyframes.
  core::Progress::Stage stage(progress, 0.05, "building the 3D map");
  std::vector<Eigen::Vector3d> world;
  for (std::size_t i = 0; i < keyframes.size(); ++i)
    for (const auto& p : keyframes[i].points) world.push_back(kfPoses[i] * p);
  const std::vector<Eigen::Vector3d> mapPoints = voxelDownsample(world, params.map_output_voxel);
  result.map.points.reserve(mapPoints.size());
  for (const auto& p : mapPoints) result.map.points.push_back(p.cast<float>());

  result.skipped = run.odometry().skipped();
  result.local_map_cells = run.odometry().map().size();
  result.peak_rss_mb = peakRssMb();
  result.static_start = run.odometry().staticStart();
  result.start_revision = run.startRevision();
  const LioState& last = run.odometry().state();
  result.gravity = last.g, result.accel_bias = last.ba, result.gyro_bias = last.bg;
  return result;
}

void writeSlamOutputs(const SlamResult& r, const std::string& outDir) {
  core::createFolder(outDir);
  io::writePointCloud(outDir + "/map.pcd", r.map);
  io::writeTum(outDir + "/odometry.tum", r.odometry);
  io::writeTum(outDir + "/optimised.tum", r.optimised);
  core::writeFileAtomic(outDir + "/scans.csv", [&](std::ostream& csv) {
    csv << "stamp,time_ms,raw_points,used_points,iterations,matched,rms_residual,degenerate,degenerate_translation,"
           "degenerate_rotation,translation_std,rotation_std_deg,weak_x,weak_y,weak_z\n";
    for (const ScanRow& row : r.scans) {
      const auto& u = row.update;
      csv << core::formatSeconds(row.stamp, 6) << ',' << row.time_ms << ',' << row.raw_points << ',' << row.used_points
          << ',' << u.iterations << ',' << u.matched << ',' << u.rms_residual << ',' << (u.degenerate ? 1 : 0) << ','
          << u.degenerate_translation << ',' << u.degenerate_rotation << ',' << u.translation_std << ','
          << u.rotation_std << ',' << u.weakest_translation.x() << ',' << u.weakest_translation.y() << ','
          << u.weakest_translation.z() << '\n';
    }
  });

  const SkipCounts& sk = r.skipped;
  std::vector<double> times;
  for (const ScanRow& row : r.scans) times.push_back(row.time_ms);
  nlohmann::json j = core::reportHeader("adit-slam", 1);
  j["log"] = r.input.log;
  j["topics"] = {{"lidar", r.lidar_topic}, {"imu", r.imu_topic}};
  j["frames"] = {{"lidar", r.lidar_frame}, {"imu", r.imu_frame}, {"base", r.base_frame}};
  j["mode"] = r.input.params.odometry.use_imu ? "lidar-inertial" : "lidar-only";
  j["scans"] = {{"processed", r.scans.size()},
                {"skipped_before_init", sk.before_init},
                {"skipped_time_backwards", sk.time_backwards},
                {"skipped_too_few_points", sk.too_few_points},
                {"imu_gaps", sk.imu_gaps},
                {"imu_samples_out_of_order", sk.imu_backwards},
                {"degenerate", r.degenerateScans()}};
  j["degenerate_intervals"] = nlohmann::json::array();
  for (const DegenerateInterval& d : r.degenerate)
    j["degenerate_intervals"].push_back(
        {{"start", d.start.seconds()}, {"end", d.end.seconds()}, {"duration_s", (d.end - d.start).seconds()}});
  j["timing_ms"] = {{"median", r.medianMs()}, {"p95", r.p95Ms()}, {"max", core::percentile(times, 1.0)}};
  j["loop_closure"] = {{"keyframes", r.keyframes},
                       {"candidates", r.loop_search.candidates},
                       {"accepted", r.loop_search.accepted},
                       {"rejected", r.loop_search.rejected},
                       {"graph_iterations", r.graph.iterations},
                       {"initial_cost", r.graph.initial_cost},
                       {"final_cost", r.graph.final_cost}};
  for (std::size_t i = 0; i < r.loops.size(); ++i)
    j["loops"].push_back({{"from", r.loop_from[i].seconds()},
                          {"to", r.loop_to[i].seconds()},
                          {"fitness_m", r.loops[i].fitness},
                          {"inlier_ratio", r.loops[i].inlier_ratio}});
  j["map"] = {
      {"points", r.map.size()}, {"voxel_m", r.input.params.map_output_voxel}, {"local_map_cells", r.local_map_cells}};
  j["length_m"] = r.odometry.length();
  j["peak_rss_mb"] = r.peak_rss_mb;
  j["start"] = r.static_start ? "still" : "moving";
  const LogOdometry::StartRevision& revised = r.start_revision;
  j["start_revision"] = {{"poses", revised.poses},
                         {"standing", revised.still},
                         {"anchor_s", r.input.params.odometry.start_anchor},
                         {"settle_s", r.input.params.odometry.start_settle},
                         {"matched_points", revised.matched},
                         {"turn_deg", revised.turn_deg}};
  const auto vec = [](const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
  j["imu_estimate"] = {
      {"gravity_m_s2", vec(r.gravity)},
      {"gravity_off_vertical_deg", core::rad2deg(std::acos(std::clamp(-r.gravity.normalized().z(), -1.0, 1.0)))},
      {"accel_bias_m_s2", vec(r.accel_bias)},
      {"gyro_bias_rad_s", vec(r.gyro_bias)}};
  core::writeFileAtomic(outDir + "/slam.json", j.dump(2) + "\n");
}

std::string slamSummaryText(const SlamResult& r) {
  return fmt::format(
      "slam: {} scans ({} skipped), {:.1f} m, {} keyframes, {} loops, {} degenerate scans, median {:.2f} ms / p95 "
      "{:.2f} ms per scan, peak memory {:.0f} MB{}{}\n",
      r.scans.size(), r.skippedScans(), r.odometry.length(), r.keyframes, r.loops.size(), r.degenerateScans(),
      r.medianMs(), r.p95Ms(), r.peak_rss_mb,
      r.static_start ? std::string() : "; the log starts in motion: no still second for gravity and the gyro bias",
      startRevisionText(r));
}

}  // namespace adit::lio
