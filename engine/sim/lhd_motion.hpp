#pragma once
// The articulated LHD loader driving a mission: a front (bucket) body and a rear
// (engine) body joined by a vertical articulation joint. The leading axle (front when
// driving forward, rear when reversing) follows the route with pure-pursuit steering
// through a lagged articulation actuator, corners rounded on arcs; the other body trails through the joint
// without side slip, as a trailer does. Bodies sit on the floor (pitch and roll from
// the floor under their wheels). Speeds are the paper's: 8.5 km/h on straights and
// 4 km/h in turns unless a leg sets its own.
//
// Body frames: origin at the axle centre on the floor, x forward, z up. The articulation
// angle is q = yaw(rear) - yaw(front): the rear body is the joint's child.

#include <functional>
#include <string>
#include <vector>

#include "engine/core/params.hpp"
#include "engine/sim/motion_track.hpp"
#include "engine/sim/world.hpp"

namespace adit::sim {

struct LhdGeometry {
  double front_length = 1.9;    ///< [m] front axle to joint
  double rear_length = 1.9;     ///< [m] joint to rear axle
  double front_overhang = 3.6;  ///< [m] front axle to the bucket's tip
  double rear_overhang = 2.2;   ///< [m] rear axle to the back
  double width = 2.7;           ///< [m]
  double track = 2.3;           ///< [m] wheel track
  double max_articulation_deg = 42;
  double turn_radius = 6.0;  ///< [m] corners of a route are driven on arcs of this radius

  template <class V>
  void visit(V& v) {
    v.field("front_length", front_length, {"m", "front axle to articulation joint", 0.5, 5});
    v.field("rear_length", rear_length, {"m", "articulation joint to rear axle", 0.5, 5});
    v.field("front_overhang", front_overhang, {"m", "front axle to bucket tip", 0, 8});
    v.field("rear_overhang", rear_overhang, {"m", "rear axle to the back", 0, 8});
    v.field("width", width, {"m", "vehicle width", 1, 5});
    v.field("track", track, {"m", "wheel track", 1, 5});
    v.field("max_articulation_deg", max_articulation_deg, {"deg", "articulation limit", 10, 60});
    v.field("turn_radius", turn_radius, {"m", "radius the route's corners are driven on", 3, 50});
  }
  double length() const { return front_overhang + front_length + rear_length + rear_overhang; }
};

struct LegSpec {
  std::string mode = "navigating";             ///< navigating | loading | dumping
  std::vector<std::vector<double>> waypoints;  ///< [[x, y], ...] for the leading axle; none = stand still
  bool reverse = false;
  double speed_kmh = 0;               ///< 0: 8.5 km/h on straights, 4 km/h in turns
  double dwell = 0;                   ///< [s] standing at the end of the leg
  double slip = 0;                    ///< share of wheel travel lost (pushing into a muck pile)
  bool teleport = false;              ///< kidnapping: put down at the first waypoint when the leg starts
  std::vector<double> occlude_front;  ///< [from_deg, to_deg] of the front 2D LiDAR hidden by the full bucket
  double occluder_range = 2.0;        ///< [m] what the hidden beams measure

  template <class V>
  void visit(V& v) {
    v.field("mode", mode, {"", "vehicle mode", -1e300, 1e300, "navigating|loading|dumping"});
    v.field("waypoints", waypoints, {"m", "route of the leading axle"});
    v.field("reverse", reverse, {"", "drive backwards"});
    v.field("speed_kmh", speed_kmh, {"km/h", "speed (0 = automatic)", 0, 30});
    v.field("dwell", dwell, {"s", "standing time at the end", 0, 3600});
    v.field("slip", slip, {"", "share of wheel travel lost", 0, 0.95});
    v.field("teleport", teleport,
            {"",
             "kidnapping: at the leg's start the front axle is put down at the first waypoint, heading to the "
             "second (articulation 0); the odometry does not see it"});
    v.field("occlude_front", occlude_front,
            {"deg",
             "sector [from, to] of the front 2D LiDAR (its own frame) that the bucket hides during the leg "
             "and its dwell"});
    v.field("occluder_range", occluder_range, {"m", "range the hidden beams of occlude_front measure", 0.1, 50});
  }
};

struct MissionSpec {
  std::vector<double> start = {10, 4, 0};  ///< x [m], y [m], yaw [deg] of the front axle
  double initial_dwell = 2.0;              ///< [s] standing still first (IMU initialisation)
  std::vector<LegSpec> legs;

  template <class V>
  void visit(V& v) {
    v.field("start", start, {"m, deg", "front axle x, y and heading"});
    v.field("initial_dwell", initial_dwell, {"s", "standing still at the start", 0, 600});
    visitList(v, "legs", legs);
  }
};

/// The result: true motion of both bodies plus what the vehicle's own sensors report.
struct LhdMotion {
  MotionTrack front, rear;
  std::vector<double> articulation;  ///< q [rad] per track sample
  std::vector<double> wheel_speed;   ///< [m/s] rear axle wheel speed per sample (signed; slip included)
  struct ModeChange {
    core::Stamp stamp;
    std::string mode;
  };
  std::vector<ModeChange> modes;
  struct LegSpan {
    core::Stamp from, to;  ///< the leg's first sample and the first sample after its dwell
  };
  std::vector<LegSpan> legs;  ///< one per mission leg
  struct Teleport {
    core::Stamp stamp;  ///< the first sample at the new place
    std::size_t leg = 0;
    core::Pose3 from, to;  ///< front body just before and just after
  };
  std::vector<Teleport> teleports;  ///< also jumps of the front and rear tracks
  double distance = 0;              ///< [m] driven by the front axle
};

/// `ground(x, y)` is the floor height the wheels roll on; `source` names the scenario
/// in errors. Throws core::Error when the route leaves free space (naming the leg and
/// the place), a teleport puts the vehicle on rock, or the route needs more articulation
/// than the vehicle has.
LhdMotion simulateLhd(const LhdGeometry& geometry, const MissionSpec& mission, const World& world,
                      const std::function<double(double, double)>& ground, core::Stamp start,
                      const std::string& source = "");

}  // namespace adit::sim
