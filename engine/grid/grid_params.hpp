#pragma once
// Parameters of `adit grid`: how the 2D LiDARs' poses are chained from a trajectory
// (frames, articulation, coverage), how the occupancy grid is built (log-odds with
// hit / miss probabilities and clamping), and the two baselines (a height slice of the
// 3D map; correlative scan-to-map matching from wheel odometry). Plain aggregates with
// defaults; visit() lists every field once for YAML and the GUI's parameter panel.

#include <string>

#include "engine/core/params.hpp"

namespace adit::grid {

struct PoseChainParams {
  std::string trajectory_frame;  ///< frame the trajectory describes (empty: the base of the log's extrinsics)
  std::string laser_topics;      ///< comma-separated LaserScan topics (empty: every LaserScan topic)
  std::string joint_topic;       ///< JointState topic (empty: the first one, if the lasers need a joint)
  std::string joint_name = "articulation_joint";  ///< joint between the trajectory's body and the lasers' body
  double max_gap = 0.5;                           ///< [s] longest gap between trajectory poses that is interpolated
  double min_coverage = 0.95;  ///< share of scans the trajectory must cover (0: map whatever is covered)

  template <class V>
  void visit(V& v) {
    v.field("trajectory_frame", trajectory_frame, {"", "frame of the trajectory (empty: base of /tf_static)"});
    v.field("laser_topics", laser_topics, {"", "comma-separated LaserScan topics (empty: all)"});
    v.field("joint_topic", joint_topic, {"", "JointState topic (empty: find by type)"});
    v.field("joint_name", joint_name, {"", "joint (and frame) between the trajectory body and the lasers' body"});
    v.field("max_gap", max_gap, {"s", "longest trajectory gap that is interpolated", 0.01, 60});
    v.field("min_coverage", min_coverage, {"", "share of scans the trajectory must cover", 0, 1});
  }
};

struct MappingParams {
  double resolution = 0.05;  ///< [m / cell]
  double p_hit = 0.7;        ///< occupancy probability a return adds to its cell
  double p_miss = 0.4;       ///< occupancy probability a beam passing through adds
  double p_min = 0.12;       ///< clamping of the cell probability
  double p_max = 0.97;
  /// [m] returns farther than this (and max-range beams) only clear, up to here. 12 m, not the
  /// laser's 80: on a sloping floor the 2D LiDAR's plane tilts with the vehicle, so a far return
  /// hits a leaning wall metres above or below the laser's height, centimetres away from where
  /// the near returns put it (doubled walls when two passes pitch differently).
  double max_range = 12;
  double min_range = 0;             ///< [m] closer returns are skipped (0: the scan's range_min)
  int beam_stride = 1;              ///< use every n-th beam
  double occupied_thresh = 0.65;    ///< written map: p above -> occupied
  double free_thresh = 0.25;        ///< written map: p below -> free
  bool tilt_projection = false;     ///< method flattened only: project through the full pose anyway (older files)
  bool near_field_thinning = true;  ///< near the sensor, where beams are denser than cells, clear with fewer beams

  template <class V>
  void visit(V& v) {
    v.field("resolution", resolution, {"m", "cell size", 0.005, 1.0});
    v.field("p_hit", p_hit, {"", "probability a return adds", 0.5, 0.999});
    v.field("p_miss", p_miss, {"", "probability a pass-through adds", 0.001, 0.5});
    v.field("p_min", p_min, {"", "lowest cell probability", 0.001, 0.5});
    v.field("p_max", p_max, {"", "highest cell probability", 0.5, 0.999});
    v.field("max_range", max_range, {"m", "farther returns only clear space", 1, 500});
    v.field("min_range", min_range, {"m", "closer returns are skipped (0: scan's range_min)", 0, 50});
    v.field("beam_stride", beam_stride, {"", "use every n-th beam", 1, 100});
    v.field("occupied_thresh", occupied_thresh, {"", "written map: occupied above", 0.5, 1});
    v.field("free_thresh", free_thresh, {"", "written map: free below", 0, 0.5});
    v.field("tilt_projection", tilt_projection,
            {"", "method flattened: project beams through roll and pitch too (= method projected)"});
    v.field("near_field_thinning", near_field_thinning, {"", "clear near the sensor with fewer beams (faster)"});
  }
};

struct SliceParams {
  std::string cloud;         ///< 3D map (empty: map.pcd next to the trajectory)
  double thickness = 0.1;    ///< [m] of the slice
  double height_offset = 0;  ///< [m] added to the 2D LiDARs' height at the first scan
  int min_points = 1;        ///< points in a cell's slice that make it occupied

  template <class V>
  void visit(V& v) {
    v.field("cloud", cloud, {"", "3D map (empty: map.pcd next to the trajectory)"});
    v.field("thickness", thickness, {"m", "slice thickness", 0.01, 2});
    v.field("height_offset", height_offset, {"m", "slice height above the 2D LiDARs' height", -5, 5});
    v.field("min_points", min_points, {"", "points in a cell that make it occupied", 1, 1000});
  }
};

struct MatchingParams {
  std::string odom_topic;          ///< Odometry topic (empty: the first one that is not ground truth)
  double update_distance = 0.2;    ///< [m] odometry travel between matched scans
  double update_angle_deg = 5;     ///< odometry rotation between matched scans
  double search_xy = 0.4;          ///< [m] half-width of the translation window
  double search_angle_deg = 4;     ///< half-width of the rotation window
  double coarse_resolution = 0.2;  ///< [m] cell of the coarse (max-pooled) level
  double angle_step_deg = 0.25;    ///< rotation step of the fine level
  double sigma = 0.05;             ///< [m] likelihood field width
  int beam_stride = 2;             ///< beams used for matching
  double local_radius = 25;        ///< [m] of the map window matched against

  template <class V>
  void visit(V& v) {
    v.field("odom_topic", odom_topic, {"", "wheel odometry topic (empty: find by type)"});
    v.field("update_distance", update_distance, {"m", "travel between matched scans", 0.01, 10});
    v.field("update_angle_deg", update_angle_deg, {"deg", "rotation between matched scans", 0.1, 90});
    v.field("search_xy", search_xy, {"m", "translation search half-width", 0.05, 5});
    v.field("search_angle_deg", search_angle_deg, {"deg", "rotation search half-width", 0.1, 45});
    v.field("coarse_resolution", coarse_resolution, {"m", "cell of the coarse search level", 0.05, 2});
    v.field("angle_step_deg", angle_step_deg, {"deg", "fine rotation step", 0.01, 5});
    v.field("sigma", sigma, {"m", "likelihood field width", 0.01, 1});
    v.field("beam_stride", beam_stride, {"", "use every n-th beam for matching", 1, 100});
    v.field("local_radius", local_radius, {"m", "radius of the matched map window", 5, 200});
  }
};

struct GridParams {
  /// projected | flattened | slice | scan-matching. projected (the default): each beam goes
  /// through the trajectory's full 3D pose, so a pitched or rolled vehicle's beams land where
  /// they hit (12-minute drive: p95 wall distance 0.070 m, no doubled walls); `adit localize`
  /// places its beams the same way through the IMU's roll and pitch (tilt.mode). flattened
  /// (the LHD paper's, kept for comparison): the trajectory flattened to x, y, yaw, so each
  /// wall is drawn where the vehicle's flat 2D scans see it (p95 0.150 m, a doubled wall where
  /// the vehicle passed tilted both ways); localize it with flat beams.
  std::string method = "projected";
  PoseChainParams chain;
  MappingParams mapping;
  SliceParams slice;
  MatchingParams matching;

  template <class V>
  void visit(V& v) {
    v.field("method", method, {"", "how the grid is made", -1e300, 1e300, "flattened|projected|slice|scan-matching"});
    visitGroup(v, "chain", chain, "poses of the 2D LiDARs from the trajectory");
    visitGroup(v, "mapping", mapping, "occupancy mapping with known poses");
    visitGroup(v, "slice", slice, "baseline: horizontal slice of the 3D map");
    visitGroup(v, "matching", matching, "baseline: 2D correlative scan matching from wheel odometry");
  }
};

/// How a grid made by `method` placed a tilted vehicle's beams (core::GridMap::beam_placement):
/// "flat" for flattened (unless tilt_projection) and scan-matching, else "tilted".
inline const char* beamPlacementOf(const std::string& method, bool tiltProjection) {
  return (method == "flattened" && !tiltProjection) || method == "scan-matching" ? "flat" : "tilted";
}

}  // namespace adit::grid
