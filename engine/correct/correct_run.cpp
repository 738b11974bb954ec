#include "engine/correct/correct_run.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "engine/core/angles.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/percentile.hpp"
#include "engine/core/report_header.hpp"
#include "engine/correct/correction_worker.hpp"
#include "engine/correct/drift_timeline.hpp"
#include "engine/correct/jump_confirmation.hpp"
#include "engine/correct/map_index_cache.hpp"
#include "engine/eval/marker_file.hpp"
#include "engine/eval/reference_source.hpp"
#include "engine/io/text_lines.hpp"
#include "engine/io/trajectory_file.hpp"
#include "engine/lio/log_odometry.hpp"
#include "engine/lio/voxel_map.hpp"

namespace adit::correct {
namespace {

using Json = nlohmann::json;

Json vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json poseJson(const core::Pose3& T) {
  const core::RollPitchYaw r = core::rollPitchYaw(T.linear());
  return {{"xyz", vec(T.translation())},
          {"rpy_deg", Json::array({core::rad2deg(r.roll), core::rad2deg(r.pitch), core::rad2deg(r.yaw)})}};
}

Json eventJson(const CorrectionEvent& e) {
  const RegistrationResult& r = e.result;
  Json j = {{"scan", e.scan},
            {"time", e.stamp.seconds()},
            {"applied_at", e.applied_at.seconds()},
            {"latency_s", (e.applied_at - e.stamp).seconds()},
            {"compute_ms", e.compute_ms},
            {"accepted", r.accepted},
            {"inlier_share", r.inlier_share},
            {"rms_residual_m", r.rms_residual},
            {"unobserved_directions", r.unobserved},
            {"weakest_std_m", r.weakest_std},
            {"weakest_direction", vec(r.weakest_direction)},
            {"jump_m", r.jump},
            {"points", r.points},
            {"delta", poseJson(e.delta)}};
  if (!r.accepted) j["rejected"] = {{"test", r.test}, {"reason", r.reason}};
  if (e.confirmed) j["confirmed"] = "refused for its size (" + r.reason + "), taken as the next correction agreed";
  return j;
}

Json summaryJson(const CorrectionResult& s, const CorrectParams& p, const std::string& logPath,
                 const std::string& mapPath) {
  std::vector<double> ms;
  std::map<std::string, std::size_t> tests;
  for (const auto& e : s.events) {
    ms.push_back(e.compute_ms);
    if (!e.result.accepted) ++tests[e.result.test];
  }
  const auto rate = [](const core::Trajectory& t) {
    return t.size() > 1 ? static_cast<double>(t.size() - 1) / (t.endTime() - t.startTime()).seconds() : 0.0;
  };
  const InitialAlignment& i = s.initial;
  Json j = core::reportHeader("adit-corrections", 1);
  j["log"] = logPath;
  j["map"] = {{"file", mapPath},
              {"points", s.map.points},
              {"non_finite_points", s.map.non_finite},
              {"coarse_cells", s.map.coarse_cells},
              {"fine_cells", s.map.fine_cells},
              {"fine_planes", s.map.fine_planes},
              {"extent_min", vec(s.map.min)},
              {"extent_max", vec(s.map.max)},
              {"load_s", s.map_load_s},
              {"index_build_s", s.map.build_s},
              {"index_cache", s.map_cache},
              {"index_mb", static_cast<double>(s.map.memory_bytes) / (1 << 20)}};
  if (!s.map.warning.empty()) j["map"]["warning"] = s.map.warning;
  j["map"]["fine_planes"] = s.map.survey_points > 0 ? "knn" : "voxel";
  if (!s.map.fine_planes_note.empty()) j["map"]["fine_planes_note"] = s.map.fine_planes_note;
  j["base_frame"] = s.base_frame;
  j["initial_alignment"] = {{"method", i.method},         {"pose", poseJson(i.pose)},
                            {"score", i.score},           {"runner_up_score", i.runner_up},
                            {"candidates", i.candidates}, {"unobserved_directions", i.registration.unobserved},
                            {"seconds", i.seconds},       {"found_at", i.at.seconds()}};
  j["rate_hz"] = p.rate_hz;
  j["clock"] = p.rate_hz == 0 ? "every scan" : p.clock;
  j["corrections"] = {{"computed", s.events.size()}, {"accepted", s.accepted}, {"rejected", s.rejected}};
  j["corrections"]["rejected_by_test"] = tests;
  j["timing_ms"] = {
      {"median", core::percentile(ms, 0.5)}, {"p95", core::percentile(ms, 0.95)}, {"max", core::percentile(ms, 1.0)}};
  j["output"] = {{"odometry_poses", s.odometry.size()},
                 {"live_poses", s.live.size()},
                 {"corrected_poses", s.corrected.size()},
                 {"odometry_rate_hz", rate(s.odometry)},
                 {"live_rate_hz", rate(s.live)}};
  Json events = Json::array();
  for (const auto& e : s.events) events.push_back(eventJson(e));
  j["events"] = events;
  return j;
}

}  // namespace

CorrectionResult runCorrection(const CorrectInput& in, core::Progress& progress) {
  const CorrectParams& params = in.params;
  const InitialGuess& guess = in.guess;
  const std::string& mapPath = in.map;
  if (params.rate_hz > 0 && params.clock != "replay" && params.clock != "immediate")
    throw core::Error("", "key 'clock'", "expected replay or immediate, not " + params.clock);
  CorrectionResult s;
  lio::LogOdometry run(in.log, params.odometry);  // checks the log before the map is loaded
  s.base_frame = run.extrinsics().base_frame;

  std::optional<core::Progress::Stage> loading(std::in_place, progress, 0.1, "loading the global map");
  progress.begin("loading the global map " + mapPath);
  const LoadedMapIndex loaded = loadMapIndex(mapPath, params.registration, params.map_cache);
  const MapIndex& map = *loaded.index;
  s.map_load_s = loaded.seconds;
  s.map = map.stats();
  s.map_cache = loaded.cache;
  loading.reset();

  std::unique_ptr<DriftTimeline> timeline;
  CorrectionWorker worker(map, params.registration);
  std::optional<CorrectionDone> landed;  // finished, but later than the current scan time (replay)
  core::Trajectory lio;                  // odometry world <- base
  std::optional<core::Stamp> lastSubmit;
  const core::Duration period = core::Duration::fromSeconds(params.rate_hz > 0 ? 1.0 / params.rate_hz : 0.0);

  JumpConfirmation confirmation(params.confirm_distance);
  const auto apply = [&](const CorrectionDone& d, core::Stamp now) {
    CorrectionEvent e;
    e.scan = d.job.scan, e.stamp = d.job.stamp, e.applied_at = now, e.compute_ms = 1e3 * d.compute_s;
    e.result = d.result;
    if (confirmation.confirms(d.result, d.job.T_lio)) {
      e.confirmed = true;
      e.result.accepted = true;
      e.result.pose = d.result.proposed;
    }
    if (e.result.accepted) {
      const core::Pose3 before = timeline->current() * d.job.T_lio;
      e.delta.linear() = e.result.pose.linear() * before.linear().transpose();
      e.delta.translation() = e.result.pose.translation() - before.translation();
      timeline->apply(d.job.stamp, e.result.pose * d.job.T_lio.inverse());
      ++s.accepted;
    } else {
      ++s.rejected;
    }
    s.events.push_back(std::move(e));
  };

  core::Progress::Stage corrections(progress, 1.0, "odometry and corrections");
  progress.begin("odometry and corrections", static_cast<std::int64_t>(run.scanCount()), "scans");
  // Until the start is known, poses wait here (and, for the search, the submap grows).
  std::vector<lio::ScanResult> waiting;
  std::vector<Eigen::Vector3d> submap;  // in the first waiting scan's body frame
  double travelled = 0;
  const bool useSubmap = guess.kind == InitialGuess::Kind::Search && params.search.submap_distance > 0;
  const auto align = [&](const std::vector<Eigen::Vector3d>& scan) {
    progress.setMessage("initial alignment");
    const core::Pose3& first = waiting.front().imu_pose;
    s.initial = alignInitial(map, scan, first, guess, params, mapPath);
    s.initial.at = waiting.back().stamp;
    timeline = std::make_unique<DriftTimeline>(s.initial.pose * first.inverse());
    for (const auto& w : waiting) s.live.push_back({w.stamp, timeline->current() * w.base_pose});
    waiting.clear();
    progress.setMessage("odometry and corrections");
  };
  run.run(progress, [&](const lio::ScanResult& r, const lio::LogOdometry::ScanPoints& scan) {
    const std::size_t index = lio.size();
    if (!lio.empty()) travelled += (r.base_pose.translation() - lio.poses().back().pose.translation()).norm();
    lio.push_back({r.stamp, r.base_pose});
    if (!timeline) {
      waiting.push_back(r);
      if (!useSubmap) {
        align(scan);
        return;
      }
      const core::Pose3 toFirst = waiting.front().imu_pose.inverse() * r.imu_pose;
      for (const auto& p : scan) submap.push_back(toFirst * p);
      submap = lio::voxelDownsample(submap, params.search.submap_voxel);
      if (travelled >= params.search.submap_distance) align(submap);
      return;
    }
    CorrectionJob job{index, r.stamp, {}, r.imu_pose, timeline->current()};
    if (params.rate_hz == 0) {  // every scan, synchronously (the job keeps no copy of the scan)
      const auto c0 = std::chrono::steady_clock::now();
      CorrectionDone d{std::move(job), registerScan(map, scan, timeline->current() * r.imu_pose, params.registration),
                       0};
      d.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
      apply(d, r.stamp);
    } else {
      // Results that have landed by this scan's time (replay: compute time passed in log time).
      if (!landed && !worker.idle()) {
        landed = params.clock == "immediate" ? worker.waitUntilStartedPlus(1e9)
                                             : worker.waitUntilStartedPlus((r.stamp - lastSubmit.value()).seconds());
      }
      if (landed && (params.clock == "immediate" || landed->compute_s <= (r.stamp - landed->job.stamp).seconds())) {
        apply(*landed, r.stamp);
        landed.reset();
      }
      if (!landed && worker.idle() && (!lastSubmit || !(r.stamp < *lastSubmit + period))) {
        job.points = scan;
        worker.submit(std::move(job));
        lastSubmit = r.stamp;
      }
    }
    s.live.push_back({r.stamp, timeline->current() * r.base_pose});
  });
  if (lio.size() < 2) throw core::Error(in.log, "", "the odometry produced fewer than two poses");
  if (!timeline) align(submap);  // the whole log was shorter than the search's submap
  // A correction still running when the log ends corrects the re-composed trajectory only.
  if (!landed && !worker.idle()) landed = worker.waitUntilStartedPlus(1e9);
  if (landed) apply(*landed, lio.endTime());

  for (const auto& p : lio.poses()) s.odometry.push_back({p.stamp, timeline->initial() * p.pose});
  s.corrected = timeline->recompose(lio);
  return s;
}

void writeCorrectionOutputs(const CorrectionResult& r, const CorrectInput& in, const std::string& outDir) {
  core::createFolder(outDir);
  io::writeTum(outDir + "/corrected.tum", r.corrected);
  io::writeTum(outDir + "/live.tum", r.live);
  io::writeTum(outDir + "/odometry.tum", r.odometry);
  core::writeFileAtomic(outDir + "/corrections.json", summaryJson(r, in.params, in.log, in.map).dump(2) + "\n");
}

std::string correctionSummaryText(const CorrectionResult& s) {
  const Eigen::Vector3d t = s.initial.pose.translation();
  return fmt::format(
             "map {} points ({} non-finite dropped), index {:.2f} s (cache {}); start by {} at ({:.2f}, {:.2f}, "
             "{:.2f}) yaw {:.1f} deg, {:.0f} % of the scan on map planes ({:.2f} s)\n",
             s.map.points, s.map.non_finite, s.map_load_s, s.map_cache, s.initial.method, t.x(), t.y(), t.z(),
             core::rad2deg(core::yawOf(s.initial.pose)), 100 * s.initial.score, s.initial.seconds) +
         (s.map.fine_planes_note.empty() ? "" : "note: " + s.map.fine_planes_note + "\n") +
         fmt::format("{} poses out (odometry {}), {} corrections: {} accepted, {} rejected\n", s.live.size(),
                     s.odometry.size(), s.events.size(), s.accepted, s.rejected);
}

InitialGuess initialGuessOf(const std::string& pose, const std::string& marker, const std::string& markers,
                            const std::string& truth) {
  InitialGuess g;
  if (!pose.empty() && !marker.empty())
    throw core::Error("", "initial-pose", "give the initial pose or the initial marker, not both");
  if (!pose.empty()) {
    const std::vector<double> v = io::text::parseFiniteNumbers(pose, 4, "x,y,z,yaw_deg", "", "initial-pose");
    g.kind = InitialGuess::Kind::Pose;
    g.position = {v[0], v[1], v[2]};
    g.yaw = core::deg2rad(v[3]);
  } else if (!marker.empty()) {
    std::string file = markers;
    if (file.empty() && !truth.empty()) file = eval::resolveReference(truth).markers;
    if (file.empty()) throw core::Error("", "initial-marker", "needs the markers (manifest.json or CSV)");
    g.kind = InitialGuess::Kind::Marker;
    g.marker = marker;
    bool found = false;
    for (const auto& m : eval::readMarkers(file))
      if (m.id == marker) g.position = m.position, found = true;
    if (!found) throw core::Error(file, "", "has no marker " + marker);
  }
  return g;
}

}  // namespace adit::correct
