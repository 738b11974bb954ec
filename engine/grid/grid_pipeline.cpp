#include "engine/grid/grid_pipeline.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/report_header.hpp"
#include "engine/grid/frame_alignment.hpp"
#include "engine/grid/map_render.hpp"
#include "engine/grid/occupancy_mapper.hpp"
#include "engine/grid/pose_chain.hpp"
#include "engine/grid/scan_matching_baseline.hpp"
#include "engine/grid/slice_baseline.hpp"
#include "engine/io/bag_reader.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/log_topics.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/io/run_folder.hpp"
#include "engine/io/text_lines.hpp"
#include "engine/io/trajectory_file.hpp"

namespace adit::grid {
namespace fs = std::filesystem;
namespace {

// Rough coverage from the topics' receive times, to refuse early.
void checkCoverage(const io::LogReader& log, const std::vector<std::string>& topics, const core::Trajectory& t,
                   const std::string& trajName, double minCoverage) {
  core::Stamp first = log.topic(topics.front())->first, last = log.topic(topics.front())->last;
  for (const auto& s : topics) first = std::min(first, log.topic(s)->first), last = std::max(last, log.topic(s)->last);
  const double span = (last - first).seconds();
  const double a = std::max(first.ns, t.startTime().ns) * 1e-9, b = std::min(last.ns, t.endTime().ns) * 1e-9;
  const double covered = std::max(0.0, b - a);
  const double share = span > 0 ? covered / span : 1.0;
  if (share + 1e-9 >= minCoverage) return;
  throw core::Error(
      trajName, "",
      fmt::format("covers {:.1f} s of the log's {:.1f} s of 2D scans ({:.0f} %; trajectory {} - {}, scans {} - {}); "
                  "allow a partial map with --partial (chain.min_coverage)",
                  covered, span, 100 * share, core::formatSeconds(t.startTime(), 3),
                  core::formatSeconds(t.endTime(), 3), core::formatSeconds(first, 3), core::formatSeconds(last, 3)));
}

std::vector<Eigen::Vector2d> pathOf(const core::Trajectory& t) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : t.poses()) out.push_back(p.pose.translation().head<2>());
  return out;
}

}  // namespace

GridResult runGrid(const GridInput& in, core::Progress& progress) {
  const GridParams& p = in.params;
  if (p.method != "projected" && p.method != "flattened" && p.method != "slice" && p.method != "scan-matching")
    throw core::Error("", "method '" + p.method + "'", "unknown (projected, flattened, slice or scan-matching)");
  const io::LogReader log(in.log);
  GridResult result;
  GridSummary& sum = result.summary;
  result.lasers = io::chooseTopics(log, p.chain.laser_topics, io::MessageKind::LaserScan, "sensor_msgs/LaserScan");
  const std::vector<std::string>& topics = result.lasers;
  sum.method = p.method;

  core::Trajectory traj;
  result.trajectory_name = in.trajectory;
  if (p.method == "scan-matching") {
    // The baseline makes its own trajectory: most of the work.
    core::Progress::Stage stage(progress, 0.8, "2D scan matching");
    ScanMatchingResult sm = runScanMatching(log, topics, p.mapping, p.matching, progress);
    traj = std::move(sm.body);
    sum.base_frame = sm.body_frame;
    result.trajectory_name = "scan matching";
  } else {
    if (in.trajectory.empty()) throw core::Error(in.log, "", "method " + p.method + " needs a trajectory");
    traj = io::readTrajectory(in.trajectory);
    sum.base_frame = p.chain.trajectory_frame.empty() ? defaultBaseFrame(log, topics) : p.chain.trajectory_frame;
    checkCoverage(log, topics, traj, in.trajectory, p.chain.min_coverage);
  }
  core::Pose2 A;
  if (!in.align_to.empty()) {
    const std::string ref = io::truthTrajectoryFor(in.align_to, sum.base_frame, "to align the map to");
    const PlanarAlignment al = alignPlanar(traj, io::readTrajectory(ref), ref);
    A = al.ref_from_est;
    sum.align_rmse = al.rmse;
    traj = transformed(traj, A);
  }
  const PoseChain chain(log, traj, sum.base_frame, topics, p.chain);
  result.joint = chain.usesJoint() ? p.chain.joint_name : "";
  if (const auto laser = chain.laserPose3(log.topic(topics.front())->frame_id, traj.startTime()))
    result.laser_height = laser->translation().z();

  core::Progress::Stage stage(progress, 1.0, "occupancy mapping");
  core::GridMap& map = result.map;
  if (p.method == "slice") {
    const std::string cloudPath =
        !p.slice.cloud.empty() ? p.slice.cloud : (fs::path(in.trajectory).parent_path() / "map.pcd").string();
    if (!fs::exists(cloudPath)) throw core::Error(cloudPath, "", "no 3D map for the slice baseline (give slice.cloud)");
    const core::PointCloud cloud = io::readPointCloud(cloudPath);
    // The slice height: the front laser's height at the trajectory's first pose, in the
    // trajectory's (and the cloud's) frame; the alignment keeps z.
    const auto laser = chain.laserPose3(log.topic(topics.front())->frame_id, traj.startTime());
    const double h = laser->translation().z() + p.slice.height_offset;
    map = sliceMap(cloud, h, A, p.slice, p.mapping.resolution);
  } else {
    OccupancyMapper mapper(p.mapping);
    io::LogStream stream = log.stream(topics);
    progress.begin("occupancy mapping", static_cast<std::int64_t>(stream.total()), "scans");
    std::vector<Ray> rays;
    double mappingS = 0;
    while (auto r = stream.next()) {
      progress.advance();
      progress.throwIfCancelled();
      const auto& scan = std::get<core::LaserScan2D>(r->message);
      ++sum.scans_total;
      const auto t0 = std::chrono::steady_clock::now();
      rays.clear();
      if (p.method == "projected" || p.mapping.tilt_projection) {
        const auto a = chain.laserPose3(scan.frame_id, scan.stamp), b = chain.laserPose3(scan.frame_id, scanEnd(scan));
        if (!a || !b) {
          ++sum.scans_uncovered;
          continue;
        }
        scanRays(scan, *a, *b, p.mapping, rays, sum.beams);
      } else {
        const auto a = chain.laserPose2(scan.frame_id, scan.stamp), b = chain.laserPose2(scan.frame_id, scanEnd(scan));
        if (!a || !b) {
          ++sum.scans_uncovered;
          continue;
        }
        scanRays(scan, *a, *b, p.mapping, rays, sum.beams);
      }
      mapper.insert(rays);
      ++sum.scans_mapped;
      mappingS += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    sum.mapping_s = mappingS;
    sum.beams_per_s = mappingS > 0 ? static_cast<double>(sum.beams.hits + sum.beams.max_range) / mappingS : 0.0;
    sum.coverage = sum.scans_total ? static_cast<double>(sum.scans_mapped) / static_cast<double>(sum.scans_total) : 0;
    if (sum.scans_mapped == 0 || sum.coverage + 1e-9 < p.chain.min_coverage) {
      throw core::Error(result.trajectory_name, "",
                        fmt::format("covers {} of the log's {} 2D scans ({:.0f} %); allow a partial map with --partial",
                                    sum.scans_mapped, sum.scans_total, 100 * sum.coverage));
    }
    map = mapper.occupancy();
  }
  sum.width = map.width, sum.height = map.height;
  // How the map placed a tilted vehicle's beams, so that `adit localize` places them the same
  // way (its tilt.mode auto): flat in the body's plane, or tilted where the laser fired them.
  map.beam_placement = beamPlacementOf(p.method, p.mapping.tilt_projection);
  result.trajectory = std::move(traj);
  result.alignment = A;
  return result;
}

void writeGridOutputs(const GridResult& r, const GridInput& in, const std::string& outDir) {
  const GridParams& p = in.params;
  const GridSummary& sum = r.summary;
  const core::GridMap& map = r.map;
  const core::Pose2& A = r.alignment;
  core::createFolder(outDir);
  io::MapWriteOptions trinary;
  trinary.occupied_thresh = p.mapping.occupied_thresh;
  trinary.free_thresh = p.mapping.free_thresh;
  io::writeGridMap(outDir + "/map.yaml", map, trinary);
  io::MapWriteOptions scale = trinary;
  scale.mode = io::MapMode::Scale;
  io::writeGridMap(outDir + "/map_prob.yaml", map, scale);
  renderMap(outDir + "/map.png", map, pathOf(r.trajectory));
  io::writeTum(outDir + "/trajectory.tum", r.trajectory);
  nlohmann::json j = core::reportHeader("adit-grid", 1);
  j["method"] = sum.method;
  j["beam_placement"] = map.beam_placement;
  j["log"] = in.log;
  j["trajectory"] = r.trajectory_name;
  j["frames"] = {{"trajectory", sum.base_frame}, {"joint", r.joint}};
  j["lasers"] = r.lasers;
  j["laser_height_m"] = std::isfinite(r.laser_height) ? nlohmann::json(r.laser_height) : nlohmann::json(nullptr);
  j["alignment"] =
      in.align_to.empty()
          ? nlohmann::json(nullptr)
          : nlohmann::json{{"to", in.align_to}, {"x", A.x}, {"y", A.y}, {"yaw", A.yaw}, {"rmse", sum.align_rmse}};
  j["scans"] = {{"total", sum.scans_total},
                {"mapped", sum.scans_mapped},
                {"uncovered", sum.scans_uncovered},
                {"coverage", sum.coverage}};
  j["beams"] = {{"hits", sum.beams.hits},
                {"max_range", sum.beams.max_range},
                {"non_finite_skipped", sum.beams.non_finite},
                {"too_close_skipped", sum.beams.too_close}};
  j["timing"] = {{"mapping_s", sum.mapping_s}, {"beams_per_s", sum.beams_per_s}};
  j["map"] = {{"width", map.width},
              {"height", map.height},
              {"resolution", map.resolution},
              {"origin", {map.origin.x, map.origin.y, 0.0}}};
  core::writeFileAtomic(outDir + "/grid.json", j.dump(2) + "\n");
}

std::string gridSummaryText(const GridResult& r, const GridInput& in) {
  const GridSummary& s = r.summary;
  std::string out = fmt::format(
      "grid ({}, frame {}): {} of {} scans mapped ({} outside the trajectory), {} returns, {} max-range, {} NaN/-Inf "
      "skipped; {} x {} cells; {:.2f} s mapping, {:.2f} M beams/s\n",
      s.method, s.base_frame, s.scans_mapped, s.scans_total, s.scans_uncovered, s.beams.hits, s.beams.max_range,
      s.beams.non_finite, s.width, s.height, s.mapping_s, s.beams_per_s * 1e-6);
  if (s.align_rmse >= 0)
    out += "aligned to " + in.align_to + " (rmse " + io::text::formatDouble(s.align_rmse, 6) + " m)\n";
  return out;
}

}  // namespace adit::grid
