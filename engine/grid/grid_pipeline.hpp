#pragma once
// The grid step: a 2D occupancy grid from a log's 2D LiDARs, by one of four methods:
//   projected      the default: each beam through the trajectory's full pose (roll and pitch
//                  too), so a vehicle pitched on a slope marks the wall where its beam hit
//   flattened      the LHD paper's: the given 3D trajectory flattened (yaw kept)
//   slice          baseline: a horizontal slice of the 3D map at the 2D LiDARs' height
//   scan-matching  baseline: 2D correlative scan-to-map matching from wheel odometry
// With align_to (a trajectory of the same frame, or a simulator run folder holding
// truth_<frame>.tum) the trajectory is first brought into that frame (planar least
// squares), so that the map can be checked against a truth map. runGrid computes the map;
// writeGridOutputs writes into the output folder:
//   map.yaml / map.pgm        trinary map_server map (0 / 100 / -1 when read back), with
//                             adit_beam_placement flat | tilted (core::GridMap)
//   map_prob.yaml / .png      the probability layer (scale mode)
//   map.png                   rendering with the trajectory
//   trajectory.tum            the trajectory the map was built from (aligned)
//   grid.json                 summary: method, beam_placement (flat | tilted: how localize
//                             places its own), frames, coverage, beam counts, timing

#include <limits>
#include <string>

#include "engine/core/grid_map.hpp"
#include "engine/core/progress.hpp"
#include "engine/core/trajectory.hpp"
#include "engine/grid/grid_params.hpp"
#include "engine/grid/scan_rays.hpp"

namespace adit::grid {

struct GridInput {
  std::string log;         ///< ROS1 bag
  std::string trajectory;  ///< TUM / KITTI (not needed by scan-matching)
  std::string align_to;    ///< empty: keep the trajectory's frame
  GridParams params;
};

struct GridSummary {
  std::string method, base_frame;
  std::size_t scans_total = 0, scans_mapped = 0, scans_uncovered = 0;
  BeamCounts beams;
  double coverage = 0;     ///< share of scans the trajectory covered
  double mapping_s = 0;    ///< [s] wall time of ray generation + mapping (no log reading)
  double beams_per_s = 0;  ///< beams (hits + max-range) per second of mapping_s
  double align_rmse = -1;  ///< [m], -1 without alignment
  int width = 0, height = 0;
};

struct GridResult {
  GridSummary summary;
  core::GridMap map;
  core::Trajectory trajectory;  ///< the trajectory the map was built from (aligned)
  std::string trajectory_name;  ///< its file, or "scan matching"
  core::Pose2 alignment;        ///< applied to the trajectory (identity without align_to)
  std::vector<std::string> lasers;
  std::string joint;  ///< the articulation joint the pose chain used, "" when none
  /// [m] the first 2D LiDAR's height at the trajectory's start, in the trajectory's frame
  /// (the 3D map's, for a SLAM trajectory): where a review cuts the 3D map's wall band. NaN
  /// when the chain cannot say.
  double laser_height = std::numeric_limits<double>::quiet_NaN();
};

/// Throws core::Error for unusable input (naming the file and what is wrong), early when it
/// can tell (coverage, frames, topics).
GridResult runGrid(const GridInput& in, core::Progress& progress);

/// Creates `outDir` and writes the files listed above.
void writeGridOutputs(const GridResult& r, const GridInput& in, const std::string& outDir);

/// "grid (flattened, frame front_body): ..." for a terminal.
std::string gridSummaryText(const GridResult& r, const GridInput& in);

}  // namespace adit::grid
