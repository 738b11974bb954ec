#include "engine/sim/simulation_products.hpp"
#include "engine/core/angles.hpp"
#include "engine/core/report_header.hpp"

#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/io/trajectory_file.hpp"
#include "engine/sim/noise.hpp"
#include "engine/sim/room_and_pillar.hpp"
#include "engine/sim/simulator.hpp"
#include "engine/sim/truth_map.hpp"

namespace adit::sim {
namespace {

core::TransformStamped tf(core::Stamp t, const std::string& parent, const std::string& child, const core::Pose3& T) {
  return core::TransformStamped{t, parent, child, T};
}

core::PointCloud cloudOf(const World& w, double density, double noise, std::uint64_t seed) {
  const SurfaceSample s = sampleSurface(w.mesh(), density, seed);
  core::PointCloud c;
  Rng rng(hashCombine(seed, 7));
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (!w.isVisibleSurface(s.points[i], s.normals[i])) continue;
    Eigen::Vector3f p = s.points[i];
    if (noise > 0)
      p += Eigen::Vector3f(static_cast<float>(rng.gaussian()), static_cast<float>(rng.gaussian()),
                           static_cast<float>(rng.gaussian())) *
           static_cast<float>(noise);
    c.points.push_back(p);
    c.intensity.push_back(static_cast<float>(s.materials[i]));
  }
  return c;
}

nlohmann::json poseJson(const core::Pose3& T) {
  const core::RollPitchYaw e = core::rollPitchYaw(T.linear());
  const Eigen::Vector3d t = T.translation();
  return {{"xyz", {t.x(), t.y(), t.z()}},
          {"rpy_deg", {core::rad2deg(e.roll), core::rad2deg(e.pitch), core::rad2deg(e.yaw)}}};
}

}  // namespace

std::vector<core::TransformStamped> staticTransforms(const Scenario& s, const LhdMotion* lhd, core::Stamp t0) {
  const SensorsSpec& sn = s.sensors;
  std::vector<core::TransformStamped> out;
  if (lhd) {
    const LhdGeometry& g = s.vehicle.lhd;
    if (sn.lidar_3d) out.push_back(tf(t0, "front_body", sn.lidar.frame_id, mountPose(sn.lidar.mount)));
    out.push_back(tf(t0, "front_body", sn.imu.frame_id, mountPose(sn.imu.mount)));
    out.push_back(tf(t0, "front_body", "articulation_joint", core::makePose3(-g.front_length, 0, 0, 0, 0, 0)));
    out.push_back(tf(t0, "articulation_link", "rear_body", core::makePose3(-g.rear_length, 0, 0, 0, 0, 0)));
    if (sn.lasers_2d) {
      out.push_back(tf(t0, "rear_body", sn.laser_front.frame_id, mountPose(sn.laser_front.mount)));
      out.push_back(tf(t0, "rear_body", sn.laser_rear.frame_id, mountPose(sn.laser_rear.mount)));
    }
  } else {
    out.push_back(tf(t0, "base_link", sn.lidar.frame_id, mountPose(sn.lidar.mount)));
    out.push_back(tf(t0, "base_link", sn.imu.frame_id, mountPose(sn.imu.mount)));
  }
  return out;
}

void writeGroundTruth(const TruthInputs& in, const std::string& dir, core::Progress& progress) {
  const OutputSpec& o = in.scenario.output;
  const auto seed = static_cast<std::uint64_t>(in.scenario.seed);
  progress.setMessage("ground-truth trajectories");
  if (in.lhd) {
    io::writeTum(dir + "/truth_front_body.tum", in.lhd->front.toTrajectory(o.ground_truth_rate));
    io::writeTum(dir + "/truth_rear_body.tum", in.lhd->rear.toTrajectory(o.ground_truth_rate));
  } else {
    io::writeTum(dir + "/truth_base_link.tum", in.drone->toTrajectory(o.ground_truth_rate));
  }
  progress.setMessage("true and survey point clouds");
  io::writePointCloud(dir + "/world_truth.pcd", cloudOf(in.world, o.truth_cloud_density, 0.0, hashCombine(seed, 201)));
  io::writePointCloud(dir + "/world_survey.pcd",
                      cloudOf(in.world, o.survey_density, o.survey_noise, hashCombine(seed, 202)));
  if (in.lhd && in.scenario.sensors.lasers_2d) {
    TruthMapSpec spec;
    spec.resolution = o.truth_map_resolution;
    spec.height_above_floor = in.scenario.sensors.laser_front.mount[2];
    spec.band_half_height = o.truth_map_band;
    const Eigen::Vector2d seedPoint = in.lhd->rear.samples().front().translation().head<2>();
    io::writeGridMap(dir + "/truth_map.yaml", makeTruthMap(in.world, in.rays, spec, seedPoint, &progress));
  }
}

void writeManifest(const TruthInputs& in, const SimulationSummary& summary, const std::string& dir) {
  const Scenario& s = in.scenario;
  const SensorsSpec& sn = s.sensors;
  nlohmann::json j = core::reportHeader("adit-simulation-manifest", 1);
  j["simulator_version"] = kSimulatorVersion;
  j["scenario"] = {
      {"name", s.name}, {"description", s.description}, {"file", s.source}, {"seed", s.seed}, {"text", s.text}};
  j["world"] = {{"type", s.world.type}, {"state", s.world.state}, {"triangles", summary.triangles}};
  if (const auto* rp = dynamic_cast<const RoomAndPillarWorld*>(&in.world)) {
    for (const auto& h : rp->headings())
      j["world"]["headings"].push_back({{"name", h.name},
                                        {"face_centre", {h.face_centre.x(), h.face_centre.y()}},
                                        {"direction", {h.direction.x(), h.direction.y()}},
                                        {"width", h.width}});
    for (std::size_t b = 0; b < rp->spec().blasts.size(); ++b)
      j["world"]["blasts"].push_back({{"heading", rp->spec().blasts[b].heading},
                                      {"advance", rp->spec().blasts[b].advance},
                                      {"applied", static_cast<int>(b) < rp->blastsApplied()}});
    for (const auto& p : rp->pillars())
      j["world"]["pillars"].push_back({p.min().x(), p.min().y(), p.max().x(), p.max().y()});
    j["world"]["dump_point"] = rp->spec().dump_point;
  }
  for (const auto& m : in.world.markers())
    j["markers"].push_back(
        {{"id", m.id}, {"distance_m", m.distance_m}, {"position", {m.position.x(), m.position.y(), m.position.z()}}});
  nlohmann::json sensors;
  if (sn.lidar_3d)
    sensors["lidar"] = {{"topic", sn.lidar.topic},     {"frame", sn.lidar.frame_id},
                        {"pattern", sn.lidar.pattern}, {"rings", sn.lidar.rings},
                        {"columns", sn.lidar.columns}, {"rate_hz", sn.lidar.rate_hz},
                        {"layout", sn.lidar.layout},   {"mount", poseJson(mountPose(sn.lidar.mount))}};
  sensors["imu"] = {{"topic", sn.imu.topic},           {"frame", sn.imu.frame_id},
                    {"rate_hz", sn.imu.rate_hz},       {"gyro_bias", sn.imu.gyro_bias},
                    {"accel_bias", sn.imu.accel_bias}, {"mount", poseJson(mountPose(sn.imu.mount))}};
  if (in.lhd) {
    if (sn.lasers_2d)
      for (const auto* l : {&sn.laser_front, &sn.laser_rear})
        sensors["lasers_2d"].push_back({{"topic", l->topic},
                                        {"frame", l->frame_id},
                                        {"rate_hz", l->rate_hz},
                                        {"fov_deg", l->fov_deg},
                                        {"step_deg", l->step_deg},
                                        {"mount", poseJson(mountPose(l->mount))}});
    if (sn.wheel_odometry)
      sensors["wheel_odometry"] = {{"topic", sn.odometry.topic},
                                   {"frame", sn.odometry.frame_id},
                                   {"child_frame", sn.odometry.child_frame_id},
                                   {"rate_hz", sn.odometry.rate_hz}};
    sensors["articulation"] = {{"topic", "/joint_states"},
                               {"joint", "articulation_joint"},
                               {"parent_frame", "articulation_joint"},
                               {"child_frame", "articulation_link"},
                               {"convention", "q = yaw(rear_body) - yaw(front_body), rotation about z"}};
    sensors["vehicle_mode"] = {{"topic", "/vehicle_mode"}, {"values", {"navigating", "loading", "dumping"}}};
    j["ground_truth"] = {{"topics", {"/ground_truth/front_body", "/ground_truth/rear_body"}},
                         {"files", {"truth_front_body.tum", "truth_rear_body.tum"}},
                         {"map", sn.lasers_2d ? "truth_map.yaml" : ""}};
    for (const auto& m : in.lhd->modes) j["modes"].push_back({{"time", m.stamp.seconds()}, {"mode", m.mode}});
    const auto& legs = s.vehicle.mission.legs;
    j["occlusions"] = nlohmann::json::array();
    for (std::size_t i = 0; i < legs.size() && i < in.lhd->legs.size(); ++i)
      if (legs[i].occlude_front.size() == 2 && sn.lasers_2d)
        j["occlusions"].push_back({{"leg", i},
                                   {"topic", sn.laser_front.topic},
                                   {"frame", sn.laser_front.frame_id},
                                   {"from", in.lhd->legs[i].from.seconds()},
                                   {"to", in.lhd->legs[i].to.seconds()},
                                   {"angles_deg", legs[i].occlude_front},
                                   {"range_m", legs[i].occluder_range}});
    // Kidnapping: the ground truth jumps, the odometry does not.
    j["events"] = nlohmann::json::array();
    for (const auto& t : in.lhd->teleports)
      j["events"].push_back({{"type", "teleport"},
                             {"time", t.stamp.seconds()},
                             {"leg", t.leg},
                             {"body", "front_body"},
                             {"from", poseJson(t.from)},
                             {"to", poseJson(t.to)},
                             {"distance_m", (t.to.translation() - t.from.translation()).head<2>().norm()}});
  } else {
    j["ground_truth"] = {{"topics", {"/ground_truth/base_link"}}, {"files", {"truth_base_link.tum"}}};
  }
  j["ground_truth"]["clouds"] = {"world_truth.pcd", "world_survey.pcd"};
  j["sensors"] = sensors;
  j["run"] = {{"duration_s", summary.duration_s},   {"distance_m", summary.distance_m},
              {"lidar_scans", summary.lidar_scans}, {"laser_scans", summary.laser_scans},
              {"imu_samples", summary.imu_samples}, {"rays", summary.rays_cast},
              {"wall_time_s", summary.wall_time_s}};
  core::writeFileAtomic(dir + "/manifest.json", j.dump(2) + "\n");
}

}  // namespace adit::sim
