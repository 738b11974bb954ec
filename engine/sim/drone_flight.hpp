#pragma once
// The inspection drone's flight along the coal roadway, as in the drone paper: it sits on
// the floor at a marker (IMU initialisation), takes off, flies down the roadway at
// 1-2 m/s at a smoothly varying height with small oscillations and slow wandering across
// the section, and stops to hover at the end.
//
// The result is the 1 kHz true motion of the drone body (its IMU frame: x forward along
// the flight, z up). It is C2-smooth (quintic blends for take-off, acceleration and
// stop; sinusoids for everything that wobbles), so IMU accelerations derived by
// differencing have no spikes. Yaw follows the roadway tangent with a small wobble.

#include <cstdint>

#include "engine/core/stamp.hpp"
#include "engine/sim/coal_roadway.hpp"
#include "engine/sim/motion_track.hpp"

namespace adit::sim {

struct DroneFlightSpec {
  double takeoff_at = 0;  ///< [m] chainage of take-off (the paper flies from markers 0, 200, 400, 600)
  double distance = 0;    ///< [m] how far to fly; 0 = to 10 m before the roadway's end (chainage length - 10)
  double speed = 1.5;     ///< [m/s] cruise
  double height_min = 1.0, height_max = 2.5;  ///< [m] above the floor, after take-off
  double oscillation = 0.08;                  ///< [m] small positional oscillations (0.5-2 Hz)
  double wobble_deg = 1.5;                    ///< roll / pitch wobble amplitude (0.5-2 Hz); yaw wobbles by 2/3 of it
  double lateral_offset_max = 0.6;            ///< [m] slow wandering across the section
  double static_start = 2.0;                  ///< [s] sitting still on the floor before take-off
  double climb_time = 4.0;                    ///< [s] smooth take-off to flight height
  double hover_end = 2.0;                     ///< [s] hovering after the stop at the end

  template <class V>
  void visit(V& v) {
    v.field("takeoff_at", takeoff_at, {"m", "chainage of take-off", 0, 1e6});
    v.field("distance", distance, {"m", "distance to fly (0 = to 10 m before the end)", 0, 1e6});
    v.field("speed", speed, {"m/s", "cruise speed", 0.2, 5});
    v.field("height_min", height_min, {"m", "lowest flight height above the floor", 0.3, 10});
    v.field("height_max", height_max, {"m", "highest flight height above the floor", 0.3, 10});
    v.field("oscillation", oscillation, {"m", "amplitude of small positional oscillations", 0, 0.3});
    v.field("wobble_deg", wobble_deg, {"deg", "amplitude of roll / pitch wobble", 0, 10});
    v.field("lateral_offset_max", lateral_offset_max, {"m", "largest slow wander off the axis", 0, 5});
    v.field("static_start", static_start, {"s", "standing still before take-off", 0, 600});
    v.field("climb_time", climb_time, {"s", "duration of the take-off climb", 1, 60});
    v.field("hover_end", hover_end, {"s", "hovering after the stop", 0, 600});
  }
};

/// Height [m] of the drone's IMU above the floor while it stands on its legs.
constexpr double kDroneStandingHeight = 0.1;

/// Throws std::invalid_argument with a clear message when the flight would leave the
/// roadway (take-off beyond its ends, distance too long) or not fit in its section.
MotionTrack makeDroneFlight(const CoalRoadwayWorld& world, const DroneFlightSpec& spec, core::Stamp start,
                            std::uint64_t seed);

}  // namespace adit::sim
