#pragma once
// What a simulation writes besides the bag: the extrinsics (/tf_static), ground-truth
// trajectories, the true and survey point clouds, the true 2D map and the manifest.

#include <string>
#include <vector>

#include "engine/core/progress.hpp"
#include "engine/core/sensor_data.hpp"
#include "engine/sim/lhd_motion.hpp"
#include "engine/sim/ray_caster.hpp"
#include "engine/sim/scenario.hpp"
#include "engine/sim/world.hpp"

namespace adit::sim {

struct SimulationSummary;

struct TruthInputs {
  const Scenario& scenario;
  const World& world;
  const RayCaster& rays;
  const LhdMotion* lhd;      ///< set for the LHD
  const MotionTrack* drone;  ///< set for the drone
};

/// The vehicle's static transforms. LHD: front_body -> os_sensor, imu_link,
/// articulation_joint; articulation_link -> rear_body; rear_body -> laser_front,
/// laser_rear. The joint (sensor_msgs/JointState "articulation_joint") rotates
/// articulation_link about z by q relative to articulation_joint. Drone: base_link ->
/// lidar frame, imu frame.
std::vector<core::TransformStamped> staticTransforms(const Scenario& s, const LhdMotion* lhd, core::Stamp t0);

/// truth_<body>.tum, world_truth.pcd, world_survey.pcd and, for the LHD, truth_map.yaml.
void writeGroundTruth(const TruthInputs& in, const std::string& dir, core::Progress& progress);

void writeManifest(const TruthInputs& in, const SimulationSummary& summary, const std::string& dir);

}  // namespace adit::sim
