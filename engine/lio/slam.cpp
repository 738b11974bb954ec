#include "engine/lio/slam.hpp"

#include <algorithm>
#include <deque>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/transform_tree.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/io/trajectory_file.hpp"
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

std::string pickTopic(const io::LogReader& log, const std::string& wanted, io::MessageKind kind, const char* what) {
  if (!wanted.empty()) {
    const io::TopicInfo* t = log.topic(wanted);
    if (!t) throw core::Error(log.path(), "", "has no topic " + wanted);
    if (t->kind != kind) throw core::Error(log.path(), "topic " + wanted, std::string("is not a ") + what + " topic");
    return wanted;
  }
  const auto topics = log.topicsOfKind(kind);
  return topics.empty() ? std::string() : topics.front();
}

struct Extrinsics {
  core::Pose3 imu_lidar = core::Pose3::Identity(), imu_base = core::Pose3::Identity();
  std::string lidar_frame, imu_frame, base_frame;
};

Extrinsics extrinsicsOf(const io::LogReader& log, const OdometryParams& p, const std::string& lidarTopic,
                        const std::string& imuTopic) {
  Extrinsics e;
  e.lidar_frame = log.topic(lidarTopic)->frame_id;
  e.imu_frame = imuTopic.empty() ? e.lidar_frame : log.topic(imuTopic)->frame_id;
  const core::TransformTree tree = log.staticTransforms();
  const auto lookup = [&](const std::string& target, const std::string& source) {
    if (target == source) return core::Pose3::Identity();
    try {
      return tree.lookup(target, source);
    } catch (const core::Error& err) {
      throw core::Error(
          log.path(), "/tf_static",
          std::string(err.reason()) + " (give odometry.extrinsic / odometry.base_frame in the parameters)");
    }
  };
  if (p.extrinsic.size() == 6) {
    e.imu_lidar = core::makePose3(p.extrinsic[0], p.extrinsic[1], p.extrinsic[2], p.extrinsic[3] * M_PI / 180,
                                  p.extrinsic[4] * M_PI / 180, p.extrinsic[5] * M_PI / 180);
  } else if (!p.extrinsic.empty()) {
    throw core::Error("", "key 'odometry.extrinsic'", "expected 6 numbers x y z roll pitch yaw");
  } else {
    e.imu_lidar = lookup(e.imu_frame, e.lidar_frame);
  }
  e.base_frame = !p.base_frame.empty()          ? p.base_frame
                 : tree.hasFrame(e.lidar_frame) ? tree.rootOf(e.lidar_frame)
                                                : e.imu_frame;
  e.imu_base = lookup(e.imu_frame, e.base_frame);
  return e;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(q * (v.size() - 1) + 0.5)))];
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
  const io::LogReader log(logPath);
  const std::string lidarTopic = pickTopic(log, op.lidar_topic, io::MessageKind::PointCloud2, "PointCloud2");
  if (lidarTopic.empty())
    throw core::Error(logPath, "", "has no sensor_msgs/PointCloud2 topic: nothing to run SLAM on");
  std::string imuTopic = op.use_imu ? pickTopic(log, op.imu_topic, io::MessageKind::Imu, "Imu") : std::string();
  if (op.use_imu && imuTopic.empty())
    throw core::Error(logPath, "", "has no sensor_msgs/Imu topic; set odometry.use_imu: false for LiDAR-only odometry");
  if (op.use_imu) {
    const io::TopicInfo *l = log.topic(lidarTopic), *i = log.topic(imuTopic);
    if (i->last < l->first || l->last < i->first)
      throw core::Error(logPath, "",
                        "the IMU (" + imuTopic + ", " + core::formatSeconds(i->first, 3) + " - " +
                            core::formatSeconds(i->last, 3) + ") and the LiDAR (" + lidarTopic + ", " +
                            core::formatSeconds(l->first, 3) + " - " + core::formatSeconds(l->last, 3) +
                            ") do not overlap in time");
  }
  const Extrinsics ex = extrinsicsOf(log, op, lidarTopic, imuTopic);
  fs::create_directories(outDir);

  Odometry odo(op, ex.imu_lidar, ex.imu_base);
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

  std::vector<std::string> topics{lidarTopic};
  if (!imuTopic.empty()) topics.push_back(imuTopic);
  io::LogStream stream = log.stream(topics);
  progress.begin("LiDAR-inertial odometry", static_cast<std::int64_t>(log.topic(lidarTopic)->count), "scans");
  struct PendingScan {
    core::LidarScan scan;
    core::Stamp end;  // computed once: the wait loop below checks it at every IMU sample
  };
  std::deque<PendingScan> pending;

  const auto handle = [&](const core::LidarScan& scan) {
    const auto r = odo.addScan(scan);
    progress.advance();
    progress.throwIfCancelled();
    if (!r) return;
    if (!summary.odometry.empty()) {
      if (!(summary.odometry.endTime() < r->stamp)) return;
      path += (r->base_pose.translation() - summary.odometry.poses().back().pose.translation()).norm();
    }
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
  };

  while (auto rec = stream.next()) {
    if (const auto* imu = std::get_if<core::ImuSample>(&rec->message)) {
      odo.addImu(*imu);
    } else {
      core::LidarScan scan = std::get<core::LidarScan>(std::move(rec->message));
      const core::Stamp end = scanEndTime(scan);
      pending.push_back({std::move(scan), end});
    }
    // A scan waits until the IMU has passed its end (or there is no IMU).
    while (!pending.empty()) {
      const auto latest = odo.latestImu();
      if (op.use_imu && (!latest || *latest < pending.front().end)) break;
      handle(pending.front().scan);
      pending.pop_front();
    }
  }
  for (const auto& s : pending) handle(s.scan);  // IMU ended first: propagate on the last sample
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

  const SkipCounts& sk = odo.skipped();
  summary.skipped = sk.before_init + sk.time_backwards + sk.too_few_points;
  summary.median_ms = percentile(times, 0.5);
  summary.p95_ms = percentile(times, 0.95);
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
  j["timing_ms"] = {{"median", summary.median_ms}, {"p95", summary.p95_ms}, {"max", percentile(times, 1.0)}};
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
