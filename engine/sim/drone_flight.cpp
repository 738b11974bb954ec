#include "engine/sim/drone_flight.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/core/angles.hpp"
#include "engine/core/pose.hpp"
#include "engine/sim/roadway_waves.hpp"

namespace adit::sim {
namespace {

constexpr double kDt = 1e-3;               // [s] 1 kHz
constexpr double kWallMargin = 1.5;        // [m] take-off and stop at least this far from an end wall
constexpr double kDroneRadius = 0.4;       // [m] rotor tips
constexpr double kPeakAcceleration = 0.5;  // [m/s^2] of the quintic speed ramps

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("drone flight: " + what); }

std::string metres(double v) {
  std::ostringstream s;
  s << v << " m";
  return s.str();
}

// Chainage along the roadway over time: standing, climbing, a quintic speed ramp up to
// cruise, cruise, a ramp down to rest, hovering.
struct AlongTrack {
  double s0 = 0, distance = 0, speed = 0, ramp = 0, start = 0, cruise = 0;

  double at(double t) const {
    const double t1 = t - start;
    if (t1 <= 0) return s0;
    if (t1 < ramp) return s0 + speed * ramp * quinticStepIntegral(t1 / ramp);
    const double t2 = t1 - ramp;
    if (t2 < cruise) return s0 + 0.5 * speed * ramp + speed * t2;
    const double t3 = std::min(t2 - cruise, ramp);
    return s0 + 0.5 * speed * ramp + speed * cruise + speed * ramp * (t3 / ramp - quinticStepIntegral(t3 / ramp));
  }
  double end() const { return start + 2 * ramp + cruise; }
};

// Oscillation of one axis: 0.5-2 Hz, amplitudes falling with frequency, bounded by
// `amplitude` and, through its acceleration bound, by `accel_budget`.
WaveSum oscillation(double amplitude, double accel_budget, std::uint64_t seed) {
  WaveSum w(3, 0.5, 2.0, 2.0, amplitude, seed);
  const double a = w.derivativeBound(2);
  if (a > accel_budget) w.scale(accel_budget / a);
  return w;
}

class Flight {
 public:
  Flight(const CoalRoadwayWorld& world, const DroneFlightSpec& spec, std::uint64_t seed) : world_(world), spec_(spec) {
    validate();
    const double osc = spec.oscillation;
    oscAlong_ = oscillation(0.3 * osc, 0.4, hashCombine(seed, 1));
    oscLateral_ = oscillation(osc, 1.2, hashCombine(seed, 2));
    oscVertical_ = oscillation(0.6 * osc, 0.8, hashCombine(seed, 3));
    wander_ = WaveSum(3, 25, 70, 0, spec.lateral_offset_max, hashCombine(seed, 4));
    const double margin = oscVertical_.derivativeBound(0) + 0.02;
    heightMid_ = 0.5 * (spec.height_min + spec.height_max);
    height_ =
        WaveSum(3, 20, 60, 0, std::max(0.0, 0.5 * (spec.height_max - spec.height_min) - margin), hashCombine(seed, 5));
    const double wobble = spec.wobble_deg * core::kRadPerDeg;
    roll_ = WaveSum(3, 0.5, 2.0, 0, wobble, hashCombine(seed, 6));
    pitch_ = WaveSum(3, 0.5, 2.0, 0, wobble, hashCombine(seed, 7));
    yaw_ = WaveSum(3, 0.5, 2.0, 0, 2.0 / 3.0 * wobble, hashCombine(seed, 8));
    groundPitch_ = -std::asin(std::clamp(world.axisAt(along_.s0).tangent.z(), -1.0, 1.0));
  }

  double duration() const { return along_.end() + spec_.hover_end; }

  core::Pose3 poseAt(double t) const {
    const double w = quinticStep((t - spec_.static_start) / spec_.climb_time);
    const double s = along_.at(t) + w * oscAlong_.value(t);
    const double lateral = w * (wander_.value(t) + oscLateral_.value(t));
    const double height =
        kDroneStandingHeight + w * (heightMid_ + height_.value(t) + oscVertical_.value(t) - kDroneStandingHeight);
    const CoalRoadwayWorld::AxisPoint a = world_.axisAt(s);
    const double heading = std::atan2(a.tangent.y(), a.tangent.x());
    core::Pose3 T = core::Pose3::Identity();
    T.linear() = core::rotationFromRpy(w * roll_.value(t), (1 - w) * groundPitch_ + w * pitch_.value(t),
                                       heading + w * yaw_.value(t));
    T.translation() = a.position + lateral * a.left + height * Eigen::Vector3d::UnitZ();
    return T;
  }

 private:
  void validate() {
    const double length = world_.length(), run = world_.spec().end_run;
    const double s0 = spec_.takeoff_at;
    if (!(s0 >= 0 && s0 <= length))
      fail("take-off at " + metres(s0) + " is beyond the roadway (chainage 0 to " + metres(length) + ")");
    const double distance = spec_.distance > 0 ? spec_.distance : length - 10 - s0;
    if (!(distance > 0))
      fail("take-off at " + metres(s0) + " leaves nothing to fly: the default flight ends at chainage " +
           metres(length - 10));
    const double s1 = s0 + distance;
    if (s1 > length + run - kWallMargin)
      fail("flying " + metres(distance) + " from " + metres(s0) + " ends at chainage " + metres(s1) +
           ", past the roadway's end wall at " + metres(length + run) + " (less " + metres(kWallMargin) + ")");
    if (!(spec_.speed > 0)) fail("speed must be positive");
    if (!(spec_.climb_time > 0) || spec_.static_start < 0 || spec_.hover_end < 0)
      fail("climb_time must be positive, static_start and hover_end not negative");
    if (!(spec_.height_min > kDroneStandingHeight + 0.2) || !(spec_.height_max >= spec_.height_min))
      fail("need " + metres(kDroneStandingHeight + 0.2) + " < height_min <= height_max");
    const double lateral = spec_.lateral_offset_max + spec_.oscillation;
    const double half = world_.spec().width / 2;
    if (half - lateral < kDroneRadius + 0.5)
      fail("lateral_offset_max + oscillation = " + metres(lateral) +
           " leaves the drone less than 0.5 m from the walls");
    const double supports = world_.spec().section == "arched" ? 0.13 : 0.02;
    const double roof = world_.roofHeight(std::min(lateral, half)) - supports - world_.spec().roughness;
    if (spec_.height_max + spec_.oscillation + 0.3 > roof)
      fail("height_max + oscillation = " + metres(spec_.height_max + spec_.oscillation) +
           " comes within 0.3 m of the roof supports at " + metres(roof));

    // Speed ramps with a bounded peak acceleration; a short flight cruises slower.
    double speed = spec_.speed, ramp = 1.875 * speed / kPeakAcceleration;
    if (speed * ramp > distance) {
      speed = std::sqrt(distance * kPeakAcceleration / 1.875);
      ramp = 1.875 * speed / kPeakAcceleration;
    }
    along_ = {s0, distance, speed, ramp, spec_.static_start + spec_.climb_time, distance / speed - ramp};
  }

  const CoalRoadwayWorld& world_;
  DroneFlightSpec spec_;
  AlongTrack along_;
  WaveSum oscAlong_, oscLateral_, oscVertical_, wander_, height_, roll_, pitch_, yaw_;
  double heightMid_ = 0, groundPitch_ = 0;
};

}  // namespace

MotionTrack makeDroneFlight(const CoalRoadwayWorld& world, const DroneFlightSpec& spec, core::Stamp start,
                            std::uint64_t seed) {
  const Flight flight(world, spec, seed);
  const auto n = static_cast<std::size_t>(std::floor(flight.duration() / kDt + 1e-9)) + 1;
  std::vector<core::Pose3> poses(std::max<std::size_t>(n, 3));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, poses.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i)
                        poses[i] = flight.poseAt(kDt * static_cast<double>(i));
                    });
  return MotionTrack(start, kDt, std::move(poses));
}

}  // namespace adit::sim
