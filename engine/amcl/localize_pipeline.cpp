#include "engine/amcl/localize_pipeline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "engine/amcl/beam_tilt.hpp"
#include "engine/amcl/localize_report.hpp"
#include "engine/amcl/localize_stats.hpp"
#include "engine/amcl/localizer.hpp"
#include "engine/core/angles.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/percentile.hpp"
#include "engine/grid/grid_params.hpp"
#include "engine/grid/scan_rays.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/log_topics.hpp"
#include "engine/io/run_folder.hpp"
#include "engine/io/text_lines.hpp"
#include "engine/io/trajectory_file.hpp"

namespace fs = std::filesystem;

namespace adit::amcl {
namespace {

const char* const kTruthPurpose = "(ground truth of the odometry's body)";

// Wheel odometry of the body on the plane, as core::Trajectory interpolates it.
std::optional<core::Pose2> odometryAt(const core::Trajectory& odom, core::Stamp s) {
  const auto p = odom.at(s);
  return p ? std::optional<core::Pose2>(core::toPose2(*p)) : std::nullopt;
}

// Why a map's beams were flat: its own YAML (adit_beam_placement, kept by copies, edits and
// merges) or else, for a map made before the YAML said so, the method in the grid.json `adit
// grid` wrote beside it; "" when they were not, or nothing says. A map drawn with flat beams is localized with flat
// beams: the map and the beams must agree on where a tilted vehicle's laser sees a wall.
std::string flatBeamsMap(const std::string& mapYaml, const core::GridMap& map) {
  if (map.beam_placement == "flat") return "the map was made with flat beams (adit_beam_placement in " + mapYaml + ")";
  if (!map.beam_placement.empty()) return "";
  const fs::path info = fs::path(mapYaml).parent_path() / "grid.json";
  std::error_code ec;
  if (!fs::is_regular_file(info, ec)) return "";
  try {
    const nlohmann::json j = nlohmann::json::parse(core::readFile(info.string()));
    const std::string method = j.value("method", "");
    return std::string(grid::beamPlacementOf(method, false)) == "flat"
               ? "the map was made with flat beams (" + info.string() + ": method " + method + ")"
               : "";
  } catch (const nlohmann::json::exception&) {
    return "";  // not the grid step's file: nothing said
  }
}

struct LatestScan {
  core::LaserScan2D scan;
  core::Stamp end;
  core::Pose2 odom_first, odom_last;
  bool valid = false;
};

}  // namespace

LocalizeResult runLocalize(const LocalizeInput& in, core::Progress& progress) {
  const AmclParams& p = in.params;
  const auto wall0 = std::chrono::steady_clock::now();
  LocalizeResult result;
  result.input = in;
  LocalizeSummary& sum = result.summary;
  const io::LoadedMap map = io::readGridMap(in.map);
  const io::LogReader log(in.log);
  const std::vector<std::string> lasers =
      io::chooseTopics(log, p.laser.laser_topics, io::MessageKind::LaserScan, "sensor_msgs/LaserScan");
  sum.odom_topic =
      io::requireTopic(log, p.motion.odom_topic, io::MessageKind::Odometry, "wheel odometry (nav_msgs/Odometry)");
  io::OdometryReadOptions flat;
  flat.flatten = true;
  flat.max_gap = p.motion.max_gap;
  flat.min_poses = 2;
  const io::OdometryTrack odom = io::readOdometryTopic(log, sum.odom_topic, flat);
  sum.body_frame = odom.child_frame;
  sum.odometry_gaps = odom.gaps.size();
  std::map<std::string, core::Pose2> mounts = io::laserMounts(log, lasers, sum.body_frame);
  std::string noTilt = p.tilt.mode == "auto" ? flatBeamsMap(in.map, map.map) : "";
  const std::unique_ptr<BeamTilt> tilt =
      noTilt.empty() ? BeamTilt::make(log, p.tilt, sum.body_frame, odom.trajectory, lasers, noTilt, progress) : nullptr;
  sum.tilt = tilt ? "imu " + tilt->imuTopic() + " (" + tilt->imuBody() + ")" : "none: " + noTilt;
  std::vector<std::string> topics = lasers;
  const bool hasMode = log.topic(p.loading.mode_topic) != nullptr;
  if (hasMode) topics.push_back(p.loading.mode_topic);

  Localizer loc(map.map, p);
  if (!p.filter.initial_pose.empty())  // checked (free space) before the log is read
    loc.initialize(io::text::parsePose2Deg(p.filter.initial_pose, "initial pose", in.map), p.filter.initial_std_xy,
                   p.filter.initial_std_yaw_deg * core::kRadPerDeg, log.startTime(), in.map);
  std::optional<core::Trajectory> initialFrom;
  if (!in.initial_pose_from.empty())
    initialFrom = io::readTrajectory(io::truthTrajectoryFor(in.initial_pose_from, sum.body_frame, kTruthPurpose));

  std::vector<core::StampedPose> poses;
  Histogram speed("speed", "km/h", 0, 0.5, 30), stdPos("position std", "m", 0, 0.01, 30),
      stdYaw("heading std", "deg", 0, 0.1, 30), clearance("wall clearance", "m", 0, 0.1, 40);
  const bool beamModel = p.laser.model == "beam";
  std::map<std::string, LatestScan> latest;
  std::map<std::string, double> clearanceOf;
  std::map<std::string, std::vector<Eigen::Vector2d>> pointsOf;  // each laser's latest points, body frame
  ReplayRecorder replay(p.replay);
  std::vector<double> updateMs;
  BeamSet beams;
  BeamCounts counts;
  bool gapPending = false;
  std::size_t nextGap = 0;
  std::optional<core::Stamp> lastStep;

  io::LogStream stream = log.stream(topics);
  progress.begin("localizing", static_cast<std::int64_t>(stream.total()), "messages");
  while (auto r = stream.next()) {
    progress.advance();
    progress.throwIfCancelled();
    if (const auto* m = std::get_if<core::ModeSample>(&r->message)) {
      loc.setMode(m->stamp, m->mode);
      continue;
    }
    const auto& scan = std::get<core::LaserScan2D>(r->message);
    ++sum.scans;
    LatestScan ls;
    ls.scan = scan;
    ls.end = grid::scanEnd(scan);
    const auto o0 = odometryAt(odom.trajectory, scan.stamp), o1 = odometryAt(odom.trajectory, ls.end);
    if (!o0 || !o1) {
      ++sum.scans_outside_odometry;
      continue;
    }
    ls.odom_first = *o0, ls.odom_last = *o1, ls.valid = true;
    // Wall clearance from this laser's returns, in the body frame.
    std::vector<Eigen::Vector2d> pts;
    const core::Pose2& mount = mounts[r->topic];
    std::size_t valid = 0;
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      const float rr = scan.ranges[i];
      // Valid as the measurement model counts it (so that a skipped scan is the only count).
      if (!std::isfinite(rr) || rr < scan.range_min || rr >= std::min<double>(scan.range_max, p.laser.max_range))
        continue;
      ++valid;
      const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
      pts.push_back(mount * Eigen::Vector2d(rr * std::cos(a), rr * std::sin(a)));
    }
    if (valid == 0) {
      ++sum.empty_scans;
      continue;
    }
    const auto& fp = p.stats.footprint;
    clearanceOf[r->topic] = fp.size() == 3 ? wallClearance(pts, fp[0], fp[1], fp[2]) : -1;
    pointsOf[r->topic] = std::move(pts);
    latest[r->topic] = std::move(ls);

    const core::Stamp t = latest[r->topic].end;
    const core::Pose2 odomT = *o1;
    while (nextGap < odom.gaps.size() && odom.gaps[nextGap].second <= t) gapPending = true, ++nextGap;
    if (!loc.initialized()) {
      if (initialFrom) {
        const auto s = initialFrom->at(t);
        if (!s) throw core::Error(in.initial_pose_from, "", "does not cover the first scan's time");
        loc.initialize(core::toPose2(*s), p.filter.initial_std_xy, p.filter.initial_std_yaw_deg * core::kRadPerDeg, t,
                       in.map);
      }
    }
    beams.clear();
    if (loc.wantsBeams(odomT)) {
      const std::optional<Eigen::Matrix3d> bodyTilt = tilt ? tilt->bodyTilt(t) : std::nullopt;
      if (tilt && !bodyTilt) ++sum.updates_flat;
      for (const auto& [topic, l] : latest) {
        if (!l.valid || std::abs((l.end - t).seconds()) > p.laser.sync_window) continue;
        const core::Pose2 first = core::between(odomT, l.odom_first), last = core::between(odomT, l.odom_last);
        if (bodyTilt)
          addScanBeams(l.scan, tilt->mount(topic), *bodyTilt, first, last, p.laser, beamModel, beams, counts);
        else
          addScanBeams(l.scan, mounts[topic], first, last, p.laser, beamModel, beams, counts);
      }
    }
    const auto c0 = std::chrono::steady_clock::now();
    const std::size_t eventsBefore = loc.events().size();
    const LocalizerStep st = loc.step(t, odomT, beams, gapPending);
    if (st.updated) {
      updateMs.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - c0).count());
      gapPending = false;
    }
    ++sum.steps;
    if (!poses.empty() && t <= poses.back().stamp) continue;  // a second laser at the same instant
    poses.push_back({t, core::toPose3(st.pose)});
    const double dt = lastStep ? (t - *lastStep).seconds() : 0.0;
    lastStep = t;
    stdPos.add(std::sqrt(std::max(0.0, 0.5 * (st.cov(0, 0) + st.cov(1, 1)))), dt);
    stdYaw.add(std::sqrt(std::max(0.0, st.cov(2, 2))) / core::kRadPerDeg, dt);
    double minClear = -1;
    for (const auto& [topic, c] : clearanceOf)
      if (c >= 0 && (minClear < 0 || c < minClear)) minClear = c;
    if (minClear >= 0) clearance.add(minClear, dt);
    result.steps.push_back(st);
    result.steps.back().stamp = t;
    if (replay.due(t, loc.events().size() != eventsBefore)) {
      std::vector<Eigen::Vector2d> scanPts;
      for (const auto& [topic, l] : latest)
        if (l.valid && std::abs((l.end - t).seconds()) <= p.laser.sync_window)
          scanPts.insert(scanPts.end(), pointsOf[topic].begin(), pointsOf[topic].end());
      replay.add(t, st.pose, loc.particles().particles(), scanPts);
    }
  }
  if (poses.empty()) throw core::Error(log.path(), "", "no 2D scan with valid beams inside the odometry's time span");
  for (std::size_t i = 1; i < odom.trajectory.size(); ++i) {
    const core::StampedPose &a = odom.trajectory[i - 1], &b = odom.trajectory[i];
    const double dt = (b.stamp - a.stamp).seconds();
    if (dt > p.motion.max_gap) continue;
    speed.add((b.pose.translation() - a.pose.translation()).head<2>().norm() / dt * 3.6, dt);
  }

  sum.updates = loc.counts().updates;
  sum.update_ms_median = core::percentile(updateMs, 0.5), sum.update_ms_p95 = core::percentile(updateMs, 0.95);
  sum.log_s = (log.endTime() - log.startTime()).seconds();
  sum.events = loc.events().size();
  for (const auto& e : loc.events()) {
    sum.delocalizations += e.kind == "delocalized";
    sum.recoveries += e.kind == "recovered";
    if (e.kind == "off_map") sum.warning = e.reason;
  }
  sum.clearance_share_above = clearance.shareAbove(p.stats.clearance_threshold);
  if (!in.truth.empty()) {
    result.accuracy =
        measureAccuracy(poses, io::readTrajectory(io::truthTrajectoryFor(in.truth, sum.body_frame, kTruthPurpose)),
                        log.startTime(), 0.5);
    result.accuracy.truth = in.truth;
    sum.position_rmse = result.accuracy.position_rmse, sum.heading_rmse_deg = result.accuracy.heading_rmse_deg;
    sum.longest_error_episode = result.accuracy.longest_episode;
  }
  result.histograms = {speed, stdPos, stdYaw, clearance};
  result.events = loc.events();
  result.counts = loc.counts();
  result.log_start = log.startTime();
  result.poses = core::Trajectory(std::move(poses));
  result.replay = replay.frames();
  sum.replay_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

void writeLocalizeOutputs(const LocalizeResult& r, const std::string& outDir) {
  core::createFolder(outDir);
  io::writeTum(outDir + "/poses.tum", r.poses);
  core::writeFileAtomic(outDir + "/covariance.csv", [&](std::ostream& csv) {
    csv << "time,x,y,yaw_deg,std_x,std_y,std_yaw_deg,cov_xy,particles,updated,agreement,state\n";
    for (const LocalizerStep& st : r.steps)
      csv << fmt::format("{},{:.4f},{:.4f},{:.3f},{:.4f},{:.4f},{:.3f},{:.6f},{},{},{:.3f},{}\n",
                         core::formatSeconds(st.stamp, 6), st.pose.x, st.pose.y, st.pose.yaw / core::kRadPerDeg,
                         std::sqrt(std::max(0.0, st.cov(0, 0))), std::sqrt(std::max(0.0, st.cov(1, 1))),
                         std::sqrt(std::max(0.0, st.cov(2, 2))) / core::kRadPerDeg, st.cov(0, 1), st.particles,
                         st.updated ? 1 : 0, st.agreement, st.state);
  });
  core::writeFileAtomic(outDir + "/events.json", eventsJson(r).dump(2) + "\n");
  if (!r.replay.empty()) writeReplay(outDir + "/replay.bin", r.replay);
  core::writeFileAtomic(outDir + "/localize.json", localizeJson(r).dump(2) + "\n");
  core::writeFileAtomic(outDir + "/localize.md", localizeMarkdown(r));
}

std::string localizeSummaryText(const LocalizeResult& r) {
  const LocalizeSummary& s = r.summary;
  std::string out = fmt::format(
      "localize (body {}): {} scans, {} filter updates (median {:.3f} ms, p95 {:.3f} ms), {} events ({} delocalized, "
      "{} "
      "recovered); {:.1f} s for {:.1f} s of log\n",
      s.body_frame, s.scans, s.updates, s.update_ms_median, s.update_ms_p95, s.events, s.delocalizations, s.recoveries,
      s.replay_s, s.log_s);
  out += "beams' tilt: " + s.tilt + "\n";
  if (s.position_rmse >= 0)
    out += fmt::format("accuracy: position RMSE {:.4f} m, heading RMSE {:.3f} deg, longest error > 0.5 m: {:.2f} s\n",
                       s.position_rmse, s.heading_rmse_deg, s.longest_error_episode);
  return out;
}

}  // namespace adit::amcl
