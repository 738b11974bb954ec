#include "engine/amcl/localize_pipeline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/amcl/localize_report.hpp"
#include "engine/amcl/localize_stats.hpp"
#include "engine/amcl/localizer.hpp"
#include "engine/core/angles.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/percentile.hpp"
#include "engine/grid/pose_chain.hpp"
#include "engine/grid/scan_rays.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/text_lines.hpp"
#include "engine/io/trajectory_file.hpp"

namespace fs = std::filesystem;

namespace adit::amcl {
namespace {

// Wheel odometry of the body (flattened, as core::Trajectory interpolates it) and its gaps.
struct Odometry {
  core::Trajectory track;
  std::vector<std::pair<core::Stamp, core::Stamp>> gaps;  ///< (before, after) longer than max_gap

  std::optional<core::Pose2> at(core::Stamp s) const {
    const auto p = track.at(s);
    return p ? std::optional<core::Pose2>(core::toPose2(*p)) : std::nullopt;
  }
};

Odometry readOdometry(const io::LogReader& log, const std::string& topic, double maxGap, std::string& bodyFrame) {
  Odometry o;
  std::vector<core::StampedPose> poses;
  io::LogStream s = log.stream({topic});
  while (auto r = s.next()) {
    const auto& m = std::get<core::OdometrySample>(r->message);
    bodyFrame = m.child_frame_id;
    if (!poses.empty() && m.stamp <= poses.back().stamp) continue;  // out of order: dropped
    if (!poses.empty() && (m.stamp - poses.back().stamp).seconds() > maxGap)
      o.gaps.emplace_back(poses.back().stamp, m.stamp);
    poses.push_back({m.stamp, core::toPose3(core::toPose2(m.pose))});
  }
  if (poses.size() < 2) throw core::Error(log.path(), "topic '" + topic + "'", "fewer than two odometry messages");
  o.track = core::Trajectory(std::move(poses));
  return o;
}

std::string truthFile(const std::string& path, const std::string& bodyFrame) {
  if (!fs::is_directory(path)) return path;
  const std::string f = path + "/truth_" + bodyFrame + ".tum";
  if (!fs::exists(f))
    throw core::Error(path, "", "the folder has no truth_" + bodyFrame + ".tum (ground truth of the odometry's body)");
  return f;
}

struct LatestScan {
  core::LaserScan2D scan;
  core::Stamp end;
  core::Pose2 odom_first, odom_last;
  bool valid = false;
};

}  // namespace

core::Pose2 parseInitialPose(const std::string& text, const std::string& source) {
  const auto v = io::text::parseNumberList(text);
  if (!v || v->size() != 3 || !std::all_of(v->begin(), v->end(), [](double d) { return std::isfinite(d); }))
    throw core::Error(source, "initial pose", "'" + text + "' is not x,y,yaw_deg (three numbers)");
  return {(*v)[0], (*v)[1], (*v)[2] * core::kRadPerDeg};
}

LocalizeSummary runLocalize(const LocalizeInputs& in, const AmclParams& p, const std::string& outDir,
                            core::Progress& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  LocalizeSummary sum;
  const io::LoadedMap map = io::readGridMap(in.map);
  const io::LogReader log(in.log);
  const std::vector<std::string> lasers = grid::laserTopicsOf(log, p.laser.laser_topics);
  sum.odom_topic = grid::odometryTopicOf(log, p.motion.odom_topic);
  const Odometry odom = readOdometry(log, sum.odom_topic, p.motion.max_gap, sum.body_frame);
  sum.odometry_gaps = odom.gaps.size();
  const core::TransformTree tree = log.staticTransforms();
  std::map<std::string, core::Pose2> mounts;
  for (const auto& t : lasers) {
    const std::string& f = log.topic(t)->frame_id;
    if (!tree.hasFrame(f) || !tree.hasFrame(sum.body_frame) || tree.rootOf(f) != tree.rootOf(sum.body_frame))
      throw core::Error(log.path(), "/tf_static",
                        "no static transform from the odometry's body frame '" + sum.body_frame +
                            "' to the 2D LiDAR frame '" + f + "'");
    mounts[t] = core::toPose2(tree.lookup(sum.body_frame, f));
  }
  std::vector<std::string> topics = lasers;
  const bool hasMode = log.topic(p.loading.mode_topic) != nullptr;
  if (hasMode) topics.push_back(p.loading.mode_topic);

  Localizer loc(map.map, p);
  if (!p.filter.initial_pose.empty())  // checked (free space) before the log is read
    loc.initialize(parseInitialPose(p.filter.initial_pose, in.map), p.filter.initial_std_xy,
                   p.filter.initial_std_yaw_deg * core::kRadPerDeg, log.startTime(), in.map);
  std::optional<core::Trajectory> initialFrom;
  if (!in.initial_pose_from.empty()) initialFrom = io::readTrajectory(truthFile(in.initial_pose_from, sum.body_frame));

  fs::create_directories(outDir);
  std::vector<core::StampedPose> poses;
  std::ostringstream csv;
  csv << "time,x,y,yaw_deg,std_x,std_y,std_yaw_deg,cov_xy,particles,updated,agreement,state\n";
  Histogram speed("speed", "km/h", 0, 0.5, 30), stdPos("position std", "m", 0, 0.01, 30),
      stdYaw("heading std", "deg", 0, 0.1, 30), clearance("wall clearance", "m", 0, 0.1, 40);
  const bool beamModel = p.laser.model == "beam";
  std::map<std::string, LatestScan> latest;
  std::map<std::string, double> clearanceOf;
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
    const auto o0 = odom.at(scan.stamp), o1 = odom.at(ls.end);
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
    if (loc.wantsBeams(odomT))
      for (const auto& [topic, l] : latest)
        if (l.valid && std::abs((l.end - t).seconds()) <= p.laser.sync_window)
          addScanBeams(l.scan, mounts[topic], core::between(odomT, l.odom_first), core::between(odomT, l.odom_last),
                       p.laser, beamModel, beams, counts);
    const auto c0 = std::chrono::steady_clock::now();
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
    csv << fmt::format("{},{:.4f},{:.4f},{:.3f},{:.4f},{:.4f},{:.3f},{:.6f},{},{},{:.3f},{}\n",
                       core::formatSeconds(t, 6), st.pose.x, st.pose.y, st.pose.yaw / core::kRadPerDeg,
                       std::sqrt(std::max(0.0, st.cov(0, 0))), std::sqrt(std::max(0.0, st.cov(1, 1))),
                       std::sqrt(std::max(0.0, st.cov(2, 2))) / core::kRadPerDeg, st.cov(0, 1), st.particles,
                       st.updated ? 1 : 0, st.agreement, st.state);
  }
  progress.finish();
  if (poses.empty()) throw core::Error(log.path(), "", "no 2D scan with valid beams inside the odometry's time span");
  for (std::size_t i = 1; i < odom.track.size(); ++i) {
    const core::StampedPose &a = odom.track[i - 1], &b = odom.track[i];
    const double dt = (b.stamp - a.stamp).seconds();
    if (dt > p.motion.max_gap) continue;
    speed.add((b.pose.translation() - a.pose.translation()).head<2>().norm() / dt * 3.6, dt);
  }

  LocalizeReport rep;
  rep.inputs = in;
  rep.params = p;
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
    rep.accuracy =
        measureAccuracy(poses, io::readTrajectory(truthFile(in.truth, sum.body_frame)), log.startTime(), 0.5);
    rep.accuracy.truth = in.truth;
    sum.position_rmse = rep.accuracy.position_rmse, sum.heading_rmse_deg = rep.accuracy.heading_rmse_deg;
    sum.longest_error_episode = rep.accuracy.longest_episode;
  }
  rep.histograms = {speed, stdPos, stdYaw, clearance};
  rep.events = loc.events();
  rep.counts = loc.counts();
  rep.log_start = log.startTime();
  sum.replay_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  rep.summary = sum;

  io::writeTum(outDir + "/poses.tum", core::Trajectory(std::move(poses)));
  core::writeFileAtomic(outDir + "/covariance.csv", csv.str());
  core::writeFileAtomic(outDir + "/events.json", eventsJson(rep).dump(2) + "\n");
  core::writeFileAtomic(outDir + "/localize.json", localizeJson(rep).dump(2) + "\n");
  core::writeFileAtomic(outDir + "/localize.md", localizeMarkdown(rep));
  return sum;
}

}  // namespace adit::amcl
