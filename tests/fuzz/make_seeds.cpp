// Writes seed inputs for every fuzz target with the engine's own writers (the ones the
// simulator and `adit` use), into OUT/<target>/: serialized ROS messages of every kind and
// PointCloud2 layout, small bags in every compression, grid maps in every mode, PCD and PLY
// in every encoding, TUM and KITTI files, every step's default parameters, a project, a
// review, zones and the sample bundle. Usage: adit_fuzz_make_seeds OUT
#include <ros/serialization.h>

#include <cstdio>
#include <filesystem>
#include <functional>

#include "engine/bundle/archive.hpp"
#include "engine/bundle/zones.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/io/bag_writer.hpp"
#include "engine/io/grid_map_file.hpp"
#include "engine/io/point_cloud_file.hpp"
#include "engine/io/ros_messages.hpp"
#include "engine/io/ros_pointcloud2.hpp"
#include "engine/io/trajectory_file.hpp"
#include "engine/project/project.hpp"
#include "engine/project/step_registry.hpp"
#include "engine/review/review.hpp"
#include "tests/fuzz/bundle_sample.hpp"

namespace fs = std::filesystem;
using namespace adit;

namespace {

std::string g_out;

std::string seedPath(const std::string& target, const std::string& name) {
  fs::create_directories(g_out + "/" + target);
  return g_out + "/" + target + "/" + name;
}

template <class M>
void serialized(const std::string& target, const std::string& name, const M& msg) {
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(msg));
  ros::serialization::OStream stream(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(stream, msg);
  core::writeFileAtomic(seedPath(target, name), std::string(bytes.begin(), bytes.end()));
}

core::LidarScan scan(std::uint32_t rows, std::uint32_t cols) {
  core::LidarScan s;
  s.stamp = core::Stamp::fromSeconds(1700000000.25);
  s.frame_id = "os_sensor";
  s.height = rows, s.width = cols;
  for (std::uint32_t r = 0; r < rows; ++r)
    for (std::uint32_t c = 0; c < cols; ++c) {
      core::LidarPoint p;
      p.position = Eigen::Vector3f(1.0f + c, 0.5f * r, 0.1f * (r + c));
      p.intensity = static_cast<float>(10 * r + c);
      p.time_offset = 1e-4f * c;
      p.ring = static_cast<std::uint16_t>(r);
      s.points.push_back(p);
    }
  return s;
}

core::ImuSample imu(bool orientation) {
  core::ImuSample m;
  m.stamp = core::Stamp::fromSeconds(1700000000.01);
  m.frame_id = "imu";
  m.has_orientation = orientation;
  m.angular_velocity = {0.01, -0.02, 0.3};
  m.linear_acceleration = {0.1, 0.2, 9.81};
  return m;
}

core::LaserScan2D laser(bool intensities) {
  core::LaserScan2D m;
  m.stamp = core::Stamp::fromSeconds(1700000000.05);
  m.frame_id = "laser_front";
  m.angle_min = -1.6f, m.angle_max = 1.6f, m.angle_increment = 0.4f;
  m.time_increment = 1e-4f, m.scan_time = 0.04f, m.range_min = 0.1f, m.range_max = 80.f;
  m.ranges = {1.f, 2.f, 3.5f, 80.5f, 0.f, 4.f, 5.f, 6.f, 7.f};
  if (intensities) m.intensities.assign(m.ranges.size(), 100.f);
  return m;
}

core::OdometrySample odometry() {
  core::OdometrySample m;
  m.stamp = core::Stamp::fromSeconds(1700000000.02);
  m.frame_id = "odom", m.child_frame_id = "base_link";
  m.pose.translation() = Eigen::Vector3d(1, 2, 0);
  m.twist(0) = 1.5;
  m.pose_covariance.diagonal().setConstant(0.01);
  return m;
}

std::vector<core::TransformStamped> transforms() {
  core::TransformStamped a, b;
  a.stamp = b.stamp = core::Stamp::fromSeconds(1700000000.0);
  a.parent_frame = "base_link", a.child_frame = "os_sensor";
  a.transform.translation() = Eigen::Vector3d(0.5, 0, 1.8);
  b.parent_frame = "base_link", b.child_frame = "laser_front";
  b.transform.translation() = Eigen::Vector3d(1.2, 0, 0.4);
  return {a, b};
}

core::JointStateSample joints() {
  core::JointStateSample m;
  m.stamp = core::Stamp::fromSeconds(1700000000.03);
  m.names = {"articulation", "boom"};
  m.positions = {0.1, -0.2};
  m.velocities = {0.01, 0.0};
  return m;
}

void messages() {
  using io::CloudFieldLayout;
  for (const auto& [layout, name] :
       {std::pair{CloudFieldLayout::Ouster, "ouster"}, std::pair{CloudFieldLayout::Velodyne, "velodyne"},
        std::pair{CloudFieldLayout::TimestampF64, "hesai"}}) {
    serialized("ros_pointcloud2", std::string(name) + "_organised", io::detail::toRos(scan(4, 8), layout));
    core::LidarScan flat = scan(1, 6);
    flat.width = 0;  // one row, not organised
    serialized("ros_pointcloud2", std::string(name) + "_row", io::detail::toRos(flat, layout));
  }
  serialized("ros_imu", "with_orientation", io::detail::toRos(imu(true)));
  serialized("ros_imu", "without_orientation", io::detail::toRos(imu(false)));
  serialized("ros_laserscan", "with_intensities", io::detail::toRos(laser(true)));
  serialized("ros_laserscan", "ranges_only", io::detail::toRos(laser(false)));
  serialized("ros_odometry", "odom", io::detail::toRos(odometry()));
  serialized("ros_tf", "two_transforms", io::detail::toRos(transforms()));
  serialized("ros_jointstate", "articulation", io::detail::toRos(joints()));
}

void bags() {
  using io::BagCompression;
  for (const auto& [c, name] : {std::pair{BagCompression::None, "none"}, std::pair{BagCompression::LZ4, "lz4"},
                                std::pair{BagCompression::BZ2, "bz2"}}) {
    io::LogWriter w(seedPath("bag", std::string("all_kinds_") + name + ".bag"), c);
    const core::Stamp t0 = core::Stamp::fromSeconds(1700000000.0);
    w.write("/tf_static", t0, transforms());
    for (int i = 0; i < 2; ++i) {
      const core::Stamp t = t0 + core::Duration::fromSeconds(0.1 * i);
      w.write("/os_cloud_node/points", t, scan(2, 4), io::CloudFieldLayout::Ouster);
      w.write("/velodyne_points", t, scan(2, 3), io::CloudFieldLayout::Velodyne);
      w.write("/imu", t, imu(i == 0));
      w.write("/scan_front", t, laser(i == 1));
      w.write("/odom", t, odometry());
      w.write("/tf", t, transforms());
      w.write("/joint_states", t, joints());
      w.write("/vehicle_mode", t, core::ModeSample{t, "loading"});
    }
    w.close();
  }
}

core::GridMap smallMap() {
  core::GridMap m(6, 4, 0.05, core::Pose2(-0.1, 0.2, 0), 0);
  for (int x = 0; x < 6; ++x) m.at(x, 0) = 100;
  m.at(2, 2) = core::GridMap::kUnknown;
  m.at(3, 2) = 40;
  return m;
}

void maps() {
  const std::string dir = g_out + "/.maps";
  for (const auto& [mode, name] : {std::pair{io::MapMode::Trinary, "trinary"}, std::pair{io::MapMode::Scale, "scale"},
                                   std::pair{io::MapMode::Raw, "raw"}}) {
    fs::create_directories(dir + "/" + name);
    io::MapWriteOptions o;
    o.mode = mode;
    io::writeGridMap(dir + "/" + name + "/map.yaml", smallMap(), o);
    core::writeFileAtomic(seedPath("map_yaml", std::string(name) + ".yaml"),
                          core::readFile(dir + "/" + name + "/map.yaml"));
    const std::string image = mode == io::MapMode::Scale ? "map.png" : "map.pgm";
    const std::string target = mode == io::MapMode::Scale ? "map_png" : "map_pgm";
    core::writeFileAtomic(seedPath(target, std::string(name) + "_" + image),
                          core::readFile(dir + "/" + name + "/" + image));
  }
  core::writeFileAtomic(seedPath("map_pgm", "plain_p2.pgm"), "P2\n# plain\n3 2\n255\n0 128 255\n254 205 0\n");
  fs::remove_all(dir);
}

void clouds() {
  core::PointCloud c;
  for (int i = 0; i < 12; ++i) {
    c.points.emplace_back(0.5f * i, 1.0f - i, 0.25f * i);
    c.intensity.push_back(static_cast<float>(i));
  }
  core::PointCloud plain = c;
  plain.intensity.clear();
  using io::CloudEncoding;
  for (const auto& [e, name] : {std::pair{CloudEncoding::Binary, "binary"}, std::pair{CloudEncoding::Ascii, "ascii"},
                                std::pair{CloudEncoding::BinaryCompressed, "binary_compressed"}}) {
    io::writePointCloud(seedPath("pcd", std::string(name) + "_intensity.pcd"), c, e);
    io::writePointCloud(seedPath("pcd", std::string(name) + "_xyz.pcd"), plain, e);
    if (e == CloudEncoding::BinaryCompressed) continue;
    io::writePointCloud(seedPath("ply", std::string(name) + "_intensity.ply"), c, e);
    io::writePointCloud(seedPath("ply", std::string(name) + "_xyz.ply"), plain, e);
  }
}

void trajectories() {
  core::Trajectory t;
  for (int i = 0; i < 5; ++i) {
    core::Pose3 p = core::Pose3::Identity();
    p.translation() = Eigen::Vector3d(i, 0.5 * i, 0.1);
    p.linear() = Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    t.push_back({core::Stamp::fromSeconds(1700000000.0 + 0.1 * i), p});
  }
  io::writeTum(seedPath("tum", "five.tum"), t);
  io::writeKitti(seedPath("kitti", "five.kitti"), t);
}

void paramsAndProject() {
  for (const project::Step& step : project::steps())
    core::writeFileAtomic(seedPath("params", step.name + ".yaml"), step.makeParams()->toYaml());
  const std::string folder = g_out + "/.project";
  fs::remove_all(folder);
  {
    project::Project p = project::Project::create(folder, "seed");
    p.save();
  }
  core::writeFileAtomic(seedPath("project_json", "new_project.json"), core::readFile(folder + ".adit/project.json"));
  fs::remove_all(folder + ".adit");
}

void reviewAndZones() {
  review::Review r;
  r.map_id = "zone", r.version = "v0002", r.map_sha256 = "5ca1ab1e", r.created = "2026-01-01T00:00:00Z";
  r.findings_run = "0003-review";
  review::Finding f;
  f.id = "F001", f.kind = "double_wall", f.severity = "warning";
  f.polygon = {{0, 0}, {1, 0}, {1, 1}};
  f.x_max = f.y_max = 1;
  f.summary = "two walls 0.3 m apart";
  f.evidence = {{"separation_m", 0.3}};
  r.findings.push_back(f);
  core::writeFileAtomic(seedPath("review", "open.json"), review::reviewJson(r));
  review::setStatus(r, "F001", "accepted", "known");
  review::sign(r, {"A. Engineer", "surveyor", "", "checked", ""}, "5ca1ab1e");
  core::writeFileAtomic(seedPath("review", "signed.json"), review::reviewJson(r));
  bundle::ZoneSet z = bundle::readZoneSet(R"({"zones": [
    {"id": "K1", "type": "keepout", "name": "stope", "polygon": [[0, 3], [1, 3], [1, 4]]},
    {"id": "S2", "type": "speed", "speed_mps": 1.5, "polygon": [[3, 3], [5, 3], [5, 5], [3, 5]]}],
    "targets": [{"name": "park", "kind": "parking", "x": 4, "y": 3.5, "yaw_deg": -45}]})",
                                          "zones.json");
  core::writeFileAtomic(seedPath("zones", "zones.json"), bundle::zoneSetJson(z));
}

void bundles() {
  const std::string file = seedPath("bundle_archive", "sample.aditbundle");
  fuzz::exportSampleBundle(file);
  for (const bundle::Member& m : bundle::readArchive(file))
    if (m.name == "manifest.json") core::writeFileAtomic(seedPath("bundle_manifest", "manifest.json"), m.bytes);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT\n", argv[0]);
    return 2;
  }
  g_out = argv[1];
  const std::vector<std::function<void()>> writers = {messages,         bags,           maps,   clouds, trajectories,
                                                      paramsAndProject, reviewAndZones, bundles};
  try {
    for (const auto& write : writers) write();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "adit_fuzz_make_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
