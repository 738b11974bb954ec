#pragma once
// Parameters of the LiDAR-inertial odometry and of loop closure, with FAST-LIO2's
// defaults where it has them (5 points per plane, plane threshold 0.1 m, up to 4
// iterations, 0.5 m scan and map voxels). Planes come from map voxels by default (as in
// VoxelMap) rather than from each point's nearest neighbours: see plane_map.hpp.

#include <string>
#include <vector>

#include "engine/core/params.hpp"

namespace adit::lio {

struct OdometryParams {
  bool use_imu = true;      ///< false: LiDAR-only with a constant-velocity prediction
  double scan_voxel = 0.5;  ///< [m] downsampling of each scan
  std::string map_point =
      "centre";  ///< knn planes: which point a map cell keeps: centre (nearest its centre, as ikd-tree) | first
  double initial_attitude_sigma_deg = 0.006;  ///< attitude uncertainty when the first scan starts the map
  double map_voxel = 0.25;  ///< [m] spacing of points kept in the local map (finer than FAST-LIO2: steel sets are thin)
  double min_range = 1.0;   ///< [m] closer returns (the vehicle itself) are dropped
  double max_range = 100.0;         ///< [m]
  int point_stride = 1;             ///< keep every n-th return before voxelising
  int min_points = 100;             ///< fewer valid points: the scan is skipped and counted
  std::string planes = "voxel";     ///< voxel: the plane of the point's map cell | knn: fitted to its nearest points
  double plane_voxel = 0.35;        ///< [m] cell of a voxel plane (0.5 m mixes steel sets, cables and wall)
  double plane_insert_voxel = 0.1;  ///< [m] downsampling (sensor frame) of the points that build the voxel planes
  int plane_max_points = 1000;  ///< a voxel plane stops accumulating after this many points (bounds a revisit's smear)
  double plane_max_thickness = 0.03;    ///< [m] thicker cells (corners, steel sets, cables on the wall) have no plane
  int plane_neighbours = 5;             ///< knn planes: map points per plane
  double plane_threshold = 0.1;         ///< [m] knn planes: largest neighbour distance from a fitted plane
  double max_neighbour_distance = 2.0;  ///< [m] knn planes: farthest neighbour accepted for a plane
  int max_iterations = 4;
  double convergence = 1e-3;                ///< [rad or m] update norm that ends the iterations
  double measurement_sigma = 0.05;          ///< [m] point-to-plane residual noise
  double local_map_radius = 120.0;          ///< [m] map points farther than this from the vehicle are removed
  double degenerate_translation_std = 0.2;  ///< [m] a scan that locates the vehicle worse than this along a direction
                                            ///< is degenerate there (voxel planes: weak but honest information is kept)
  double degenerate_rotation_std = 0.5;     ///< [deg] the same for rotations
  double gyro_noise = 0.01;                 ///< [rad/s] per-sample gyro noise used in propagation
  double accel_noise = 0.1;                 ///< [m/s^2] per-sample accelerometer noise
  double gyro_bias_noise = 1e-4;            ///< [rad/s^2]
  double accel_bias_noise = 1e-3;           ///< [m/s^3]
  // At the start the levelling puts the accelerometer's horizontal bias into the attitude,
  // where it is exact until the vehicle turns. A loose prior on bias and gravity (0.03 and
  // 0.01 m/s^2) let the filter explain a few scans' along-roadway pull at a take-off (the
  // view of the rough floor changes fast near the ground) as an acceleration, which the LiDAR
  // cannot take back along a degenerate roadway: take-off at M200 of the 1000 m roadway
  // gained 0.17 m along it, 0.08 m with these. The bias still follows its random walk.
  double initial_accel_bias_sigma = 0.003;  ///< [m/s^2] accelerometer bias uncertainty at the start
  double initial_gravity_sigma = 0.003;     ///< [m/s^2] per axis of the levelled gravity vector at the start
  double init_time = 1.0;                   ///< [s] static period averaged for gravity and gyro bias
  // The start window counts as static when the IMU's spread and mean stay within these
  // (standing on a running machine: vibration of a few 0.01 m/s^2 and 0.01 rad/s).
  double static_accel_spread = 0.25;           ///< [m/s^2] RMS of the acceleration about its mean
  double static_gyro_spread = 0.05;            ///< [rad/s] RMS of the rate about its mean
  double static_gravity_tolerance = 0.15;      ///< [m/s^2] of the mean acceleration's norm from 9.81
  double moving_start_velocity_sigma = 1.0;    ///< [m/s] velocity uncertainty of a moving start
  double moving_start_gyro_bias_sigma = 0.01;  ///< [rad/s] gyro bias uncertainty of a moving start
  double moving_start_gravity_sigma = 0.03;    ///< [m/s^2] per axis of gravity at a moving start
  double start_anchor = 2.0;   ///< [s] after the motion began: the poses before it are revised against those after
  double start_settle = 10.0;  ///< [s] after the motion began: the poses up to it make the map the start is revised on
  std::string lidar_topic;     ///< empty: the log's first PointCloud2 topic
  std::string imu_topic;       ///< empty: the log's first Imu topic
  std::string base_frame;      ///< empty: the root of the LiDAR's /tf_static tree
  std::vector<double>
      extrinsic;  ///< empty: from /tf_static; else x y z roll pitch yaw [m, deg] of the LiDAR in the IMU frame

  template <class V>
  void visit(V& v) {
    v.field("use_imu", use_imu, {"", "tightly coupled IMU (false: LiDAR only)"});
    v.field("scan_voxel", scan_voxel, {"m", "scan downsampling voxel", 0.05, 5});
    v.field("map_voxel", map_voxel, {"m", "local map point spacing", 0.05, 5});
    v.field("map_point", map_point, {"", "knn planes: point a map cell keeps", -1e300, 1e300, "first|centre"});
    v.field("initial_attitude_sigma_deg", initial_attitude_sigma_deg,
            {"deg", "attitude uncertainty when the map starts", 1e-4, 10});
    v.field("min_range", min_range, {"m", "closest return used", 0, 50});
    v.field("max_range", max_range, {"m", "farthest return used", 1, 1000});
    v.field("point_stride", point_stride, {"", "keep every n-th return", 1, 100});
    v.field("min_points", min_points, {"", "fewest valid points in a scan", 10, 100000});
    v.field("planes", planes, {"", "where a point's plane comes from", -1e300, 1e300, "voxel|knn"});
    v.field("plane_voxel", plane_voxel, {"m", "cell of a voxel plane", 0.1, 5});
    v.field("plane_insert_voxel", plane_insert_voxel,
            {"m", "downsampling of the points that build the planes", 0.01, 5});
    v.field("plane_max_points", plane_max_points, {"", "points a voxel plane accumulates", 8, 100000});
    v.field("plane_max_thickness", plane_max_thickness, {"m", "thickest cell that has a plane", 0.001, 1});
    v.field("plane_neighbours", plane_neighbours, {"", "knn planes: map points per plane", 3, 20});
    v.field("plane_threshold", plane_threshold, {"m", "knn planes: plane fit tolerance", 0.01, 1});
    v.field("max_neighbour_distance", max_neighbour_distance, {"m", "knn planes: farthest plane neighbour", 0.2, 10});
    v.field("max_iterations", max_iterations, {"", "IEKF iterations per scan", 1, 20});
    v.field("convergence", convergence, {"", "update norm that stops iterating", 1e-6, 1});
    v.field("measurement_sigma", measurement_sigma, {"m", "point-to-plane noise", 0.001, 1});
    v.field("local_map_radius", local_map_radius, {"m", "radius of the local map", 10, 2000});
    v.field("degenerate_translation_std", degenerate_translation_std,
            {"m", "one scan's position uncertainty above which a direction is degenerate", 0.001, 100});
    v.field("degenerate_rotation_std", degenerate_rotation_std,
            {"deg", "one scan's rotation uncertainty above which a direction is degenerate", 0.001, 180});
    v.field("gyro_noise", gyro_noise, {"rad/s", "gyro noise", 1e-6, 1});
    v.field("accel_noise", accel_noise, {"m/s^2", "accelerometer noise", 1e-6, 10});
    v.field("gyro_bias_noise", gyro_bias_noise, {"rad/s^2", "gyro bias random walk", 0, 1});
    v.field("accel_bias_noise", accel_bias_noise, {"m/s^3", "accelerometer bias random walk", 0, 1});
    v.field("initial_accel_bias_sigma", initial_accel_bias_sigma,
            {"m/s^2", "accelerometer bias uncertainty at the start", 1e-6, 10});
    v.field("initial_gravity_sigma", initial_gravity_sigma, {"m/s^2", "gravity uncertainty at the start", 1e-6, 10});
    v.field("init_time", init_time, {"s", "static time for IMU initialisation", 0.1, 30});
    v.field("static_accel_spread", static_accel_spread,
            {"m/s^2", "largest acceleration spread of a static start", 0.001, 10});
    v.field("static_gyro_spread", static_gyro_spread, {"rad/s", "largest rate spread of a static start", 1e-4, 10});
    v.field("static_gravity_tolerance", static_gravity_tolerance,
            {"m/s^2", "largest deviation of a static start's mean acceleration from 9.81", 0.001, 10});
    v.field("moving_start_velocity_sigma", moving_start_velocity_sigma,
            {"m/s", "velocity uncertainty of a moving start", 1e-3, 100});
    v.field("moving_start_gyro_bias_sigma", moving_start_gyro_bias_sigma,
            {"rad/s", "gyro bias uncertainty of a moving start", 1e-6, 1});
    v.field("moving_start_gravity_sigma", moving_start_gravity_sigma,
            {"m/s^2", "gravity uncertainty of a moving start", 1e-6, 10});
    v.field("start_anchor", start_anchor,
            {"s",
             "after the motion began: the poses before it are carried back from it by the gyro and registered against "
             "the map of those after it (0: as filtered)",
             0, 30});
    v.field("start_settle", start_settle,
            {"s", "after the motion began: the poses up to it make that map and teach the gyro bias", 0, 60});
    v.field("lidar_topic", lidar_topic, {"", "PointCloud2 topic (empty: find by type)"});
    v.field("imu_topic", imu_topic, {"", "Imu topic (empty: find by type)"});
    v.field("base_frame", base_frame, {"", "frame of the output trajectory (empty: root of the LiDAR's tf tree)"});
    v.field("extrinsic", extrinsic, {"m, deg", "LiDAR in IMU frame: x y z roll pitch yaw (empty: /tf_static)"});
  }
};

struct LoopClosureParams {
  bool enabled = true;
  double keyframe_distance = 1.0;  ///< [m]
  double keyframe_angle_deg = 10.0;
  double search_radius = 10.0;   ///< [m] candidate keyframes this close
  double min_separation = 30.0;  ///< [m] of path between a keyframe and a candidate
  int submap_keyframes = 10;     ///< candidate submap: this many keyframes each side
  double max_fitness = 0.15;     ///< [m] RMS point-to-plane residual of an accepted loop
  double min_inlier_ratio = 0.6;
  double loop_sigma = 0.05;  ///< [m] loop constraint noise (rotation: /10 m)

  template <class V>
  void visit(V& v) {
    v.field("enabled", enabled, {"", "detect and close loops"});
    v.field("keyframe_distance", keyframe_distance, {"m", "travel between keyframes", 0.1, 50});
    v.field("keyframe_angle_deg", keyframe_angle_deg, {"deg", "rotation between keyframes", 1, 180});
    v.field("search_radius", search_radius, {"m", "loop candidate radius", 1, 100});
    v.field("min_separation", min_separation, {"m", "path length before a place may close a loop", 5, 10000});
    v.field("submap_keyframes", submap_keyframes, {"", "candidate submap half-size", 1, 100});
    v.field("max_fitness", max_fitness, {"m", "largest RMS residual of an accepted loop", 0.01, 2});
    v.field("min_inlier_ratio", min_inlier_ratio, {"", "smallest inlier share of an accepted loop", 0.1, 1});
    v.field("loop_sigma", loop_sigma, {"m", "loop constraint noise", 0.001, 10});
  }
};

struct SlamParams {
  OdometryParams odometry;
  LoopClosureParams loop_closure;
  double map_output_voxel = 0.1;  ///< [m] voxel of the written 3D map

  template <class V>
  void visit(V& v) {
    visitGroup(v, "odometry", odometry, "LiDAR-inertial odometry");
    visitGroup(v, "loop_closure", loop_closure, "loop closure and pose graph");
    v.field("map_output_voxel", map_output_voxel, {"m", "voxel of the written 3D map", 0.02, 5});
  }
};

}  // namespace adit::lio
