#pragma once
// `adit simulate`: runs a scenario and writes what a real vehicle's log would hold plus
// the ground truth to measure every later step against:
//   log.bag            ROS1 bag (LZ4 by default) with every sensor topic, /tf_static,
//                      and /ground_truth/<body> (nav_msgs/Odometry in frame "world")
//   truth_<body>.tum   ground-truth trajectory of each body
//   world_truth.pcd    the true 3D surface of the world (the drone's prior map source)
//   world_survey.pcd   a "survey" of it with its own noise and density
//   truth_map.yaml/pgm the true 2D occupancy map at the 2D LiDARs' height (LHD)
//   manifest.json      scenario, seed, simulator version, markers, headings, blasts,
//                      sensor setup (topics, frames, rates, mounts), modes, occluded
//                      sectors of the front 2D LiDAR, events (teleports), timings
// Everything is validated before anything is written; the output folder appears
// complete or not at all.

#include <string>

#include "engine/core/progress.hpp"
#include "engine/sim/scenario.hpp"

namespace adit::sim {

/// Changes whenever the simulator's output for a given scenario changes (cache key).
constexpr const char* kSimulatorVersion = "3";

struct SimulationSummary {
  std::string out_dir;
  double duration_s = 0;  ///< simulated time
  double distance_m = 0;  ///< driven / flown
  std::size_t lidar_scans = 0, laser_scans = 0, imu_samples = 0;
  std::size_t triangles = 0;
  double wall_time_s = 0;
  double rays_cast = 0;
};

/// Throws core::Error for bad scenarios (naming the key and line) and when `outDir`
/// exists and is not empty (nothing is overwritten).
SimulationSummary simulate(const Scenario& scenario, const std::string& outDir, core::Progress& progress);

/// "simulated NAME: 60.0 s, 84.1 m, ..." for a terminal.
std::string simulationSummaryText(const Scenario& scenario, const SimulationSummary& summary);

}  // namespace adit::sim
