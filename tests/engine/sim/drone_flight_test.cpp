#include "engine/sim/drone_flight.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/pose.hpp"
#include "engine/sim/coal_roadway.hpp"
#include "engine/sim/ray_caster.hpp"

using namespace adit::sim;
using adit::core::Duration;
using adit::core::Stamp;

namespace {

const CoalRoadwayWorld& roadway() {
  static const CoalRoadwayWorld w(CoalRoadwaySpec{}, 3);
  return w;
}

const Stamp kStart = Stamp::fromSeconds(1700000000.0);

DroneFlightSpec fromMarker(double chainage, double distance = 0) {
  DroneFlightSpec s;
  s.takeoff_at = chainage;
  s.distance = distance;
  return s;
}

// The flight from marker 600 to 10 m before the end (390 m), built once.
const MotionTrack& flight600() {
  static const MotionTrack t = makeDroneFlight(roadway(), fromMarker(600), kStart, 42);
  return t;
}

Stamp at(const MotionTrack& t, double seconds) { return t.startTime() + Duration::fromSeconds(seconds); }
double duration(const MotionTrack& t) { return (t.endTime() - t.startTime()).seconds(); }

}  // namespace

TEST(DroneFlight, StandsStillOnTheFloorAtTheTakeoffMarkerFirst) {
  const MotionTrack& t = flight600();
  const DroneFlightSpec spec = fromMarker(600);
  const Marker m600 = roadway().markers()[6];
  ASSERT_EQ(m600.id, "M600");
  const Eigen::Vector3d p0 = t.samples().front().translation();
  EXPECT_LT((p0.head<2>() - m600.position.head<2>()).norm(), 0.05);
  EXPECT_NEAR(p0.z() - m600.position.z(), kDroneStandingHeight, 1e-9);
  for (double s = 0; s < spec.static_start; s += 0.01) {
    EXPECT_LT(t.velocityAt(at(t, s)).norm(), 1e-9) << s;
    EXPECT_LT(t.angularVelocityAt(at(t, s)).norm(), 1e-9) << s;
  }
  EXPECT_GT(t.velocityAt(at(t, spec.static_start + spec.climb_time / 2)).norm(), 0.1);  // climbing
  // Standing, the body's x axis points down the roadway.
  const Eigen::Vector3d x = t.samples().front().linear().col(0);
  EXPECT_GT(x.dot(roadway().axisAt(600).tangent), 0.9999);
}

TEST(DroneFlight, StaysInsideTheRoadwayWithClearanceAndInTheHeightBandAfterTakeoff) {
  const MotionTrack& t = flight600();
  const DroneFlightSpec spec = fromMarker(600);
  const double airborne = spec.static_start + spec.climb_time;
  double lo = 1e9, hi = -1e9;
  for (double s = airborne; s <= duration(t); s += 0.05) {
    const Eigen::Vector3d p = t.poseAt(at(t, s)).translation();
    ASSERT_TRUE(roadway().isFree(p.x(), p.y(), 0.5)) << "t " << s;
    const double h = p.z() - roadway().floorHeight(p.x(), p.y());
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  for (double s = 0; s <= duration(t); s += 0.05) {
    const Eigen::Vector3d p = t.poseAt(at(t, s)).translation();
    ASSERT_TRUE(roadway().isFree(p.x(), p.y(), 0.5)) << "t " << s;
  }
  EXPECT_GE(lo, spec.height_min);
  EXPECT_LE(hi, spec.height_max);
  EXPECT_GT(hi - lo, 0.5);  // the height really varies
}

TEST(DroneFlight, KeepsClearOfRockSupportsCablesAndPipe) {
  const MotionTrack& t = flight600();
  const RayCaster caster(roadway().mesh());
  double nearest = 1e9;
  for (double s = 0; s <= duration(t); s += 0.5) {
    const Eigen::Vector3f p = t.poseAt(at(t, s)).translation().cast<float>();
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k) {
          if (i == 0 && j == 0 && k == 0) continue;
          const Eigen::Vector3f d = Eigen::Vector3f(i, j, k).normalized();
          const RayHit h = caster.cast(p, d, 0.0f, 1e4f);
          ASSERT_TRUE(h.hit);
          if (s > 6.5 || k >= 0)
            nearest = std::min(nearest, static_cast<double>(h.range));  // not the floor at take-off
        }
  }
  EXPECT_GT(nearest, 0.6);
}

TEST(DroneFlight, CruisesWithinTwentyPercentOfTheSpecifiedSpeed) {
  const MotionTrack& t = flight600();
  const double speed = fromMarker(600).speed;
  const double from = 20, to = duration(t) - 20;  // past the take-off and the speed ramps
  double sum = 0;
  int n = 0;
  for (double s = from; s <= to; s += 0.1, ++n) {
    const double v = t.velocityAt(at(t, s)).norm();
    ASSERT_GT(v, 0.8 * speed) << s;
    ASSERT_LT(v, 1.2 * speed) << s;
    sum += v;
  }
  EXPECT_NEAR(sum / n, speed, 0.05 * speed);
  // 390 m at 1.5 m/s plus standing, climb, ramps and hover.
  EXPECT_NEAR(duration(t), 390 / 1.5 + 2 + 4 + 5.625 + 2, 1.0);
}

TEST(DroneFlight, AccelerationsStayBoundedWithoutSpikesEverywhere) {
  const MotionTrack& t = flight600();
  double maxAccel = 0, maxStep = 0, maxRate = 0;
  Eigen::Vector3d prev = t.accelerationAt(t.startTime());
  for (std::size_t i = 1; i < t.size(); ++i) {
    const Stamp s = t.startTime() + Duration::fromSeconds(1e-3 * static_cast<double>(i));
    const Eigen::Vector3d a = t.accelerationAt(s);
    maxAccel = std::max(maxAccel, a.norm());
    maxStep = std::max(maxStep, (a - prev).norm());
    maxRate = std::max(maxRate, t.angularVelocityAt(s).norm());
    prev = a;
  }
  EXPECT_LT(maxAccel, 3.0);
  EXPECT_LT(maxStep, 0.05);  // per millisecond: the acceleration is continuous (jerk < 50 m/s^3)
  EXPECT_LT(maxRate, 1.0);   // [rad/s] wobble only
}

TEST(DroneFlight, YawFollowsTheRoadwayTangentWithASmallWobble) {
  const MotionTrack& t = flight600();
  for (double s = 10; s <= duration(t); s += 1.0) {
    const adit::core::Pose3 T = t.poseAt(at(t, s));
    const Eigen::Vector3d& p = T.translation();
    // Nearest axis point by a local search around the drone's progress.
    double best = 0, bestD = 1e9;
    for (double c = 590; c <= 1000; c += 0.25) {
      const double d = (roadway().axisAt(c).position.head<2>() - p.head<2>()).norm();
      if (d < bestD) bestD = d, best = c;
    }
    const Eigen::Vector3d tan = roadway().axisAt(best).tangent;
    const double heading = std::atan2(tan.y(), tan.x());
    EXPECT_LT(std::abs(adit::core::wrapAngle(adit::core::yawOf(T) - heading)), 2.0 * M_PI / 180) << s;
    const auto rpy = adit::core::rollPitchYaw(T.linear());
    EXPECT_LT(std::abs(rpy.roll), 2.0 * M_PI / 180) << s;
    EXPECT_LT(std::abs(rpy.pitch), 2.0 * M_PI / 180) << s;
  }
}

TEST(DroneFlight, FliesToTenMetresBeforeTheEndByDefaultAndStops) {
  const MotionTrack& t = flight600();
  const Eigen::Vector3d end = t.samples().back().translation();
  EXPECT_LT((end.head<2>() - roadway().axisAt(990).position.head<2>()).norm(), 0.8);
  EXPECT_LT(t.velocityAt(t.endTime()).norm(), 0.5);  // hovering: oscillations only
}

TEST(DroneFlight, SameSeedSameFlightOtherSeedOtherFlight) {
  const DroneFlightSpec spec = fromMarker(200, 40);
  const MotionTrack a = makeDroneFlight(roadway(), spec, kStart, 9), b = makeDroneFlight(roadway(), spec, kStart, 9);
  const MotionTrack c = makeDroneFlight(roadway(), spec, kStart, 10);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); i += 97) ASSERT_TRUE(a.samples()[i].isApprox(b.samples()[i], 0.0)) << i;
  ASSERT_EQ(a.size(), c.size());
  EXPECT_GT((a.samples()[a.size() / 2].translation() - c.samples()[a.size() / 2].translation()).norm(), 1e-3);
  EXPECT_EQ(a.startTime(), kStart);
  EXPECT_DOUBLE_EQ(a.dt(), 1e-3);
}

TEST(DroneFlight, TakesOffFromEveryPaperMarker) {
  for (double m : {0.0, 200.0, 400.0, 600.0}) {
    const MotionTrack t = makeDroneFlight(roadway(), fromMarker(m, 30), kStart, 1);
    const Eigen::Vector3d p0 = t.samples().front().translation();
    EXPECT_LT((p0.head<2>() - roadway().axisAt(m).position.head<2>()).norm(), 1e-9) << m;
    const Eigen::Vector3d p1 = t.samples().back().translation();
    EXPECT_NEAR((p1.head<2>() - p0.head<2>()).norm(), 30, 1.0) << m;
  }
}

TEST(DroneFlight, ShortFlightsSlowDownInsteadOfAcceleratingHarder) {
  const MotionTrack t = makeDroneFlight(roadway(), fromMarker(400, 3), kStart, 2);
  double maxAccel = 0;
  for (std::size_t i = 1; i + 1 < t.size(); ++i)
    maxAccel = std::max(maxAccel, t.accelerationAt(t.startTime() + Duration::fromSeconds(1e-3 * i)).norm());
  EXPECT_LT(maxAccel, 3.0);
}

TEST(DroneFlight, RejectsFlightsThatLeaveTheRoadway) {
  const auto message = [](const DroneFlightSpec& s) {
    try {
      makeDroneFlight(roadway(), s, kStart, 1);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(fromMarker(1200)).find("beyond the roadway"), std::string::npos);
  EXPECT_NE(message(fromMarker(995)).find("nothing to fly"), std::string::npos);
  EXPECT_NE(message(fromMarker(600, 500)).find("past the roadway's end wall"), std::string::npos);
  DroneFlightSpec wide = fromMarker(0, 50);
  wide.lateral_offset_max = 2.0;
  EXPECT_NE(message(wide).find("walls"), std::string::npos);
  DroneFlightSpec high = fromMarker(0, 50);
  high.height_max = 3.4;
  EXPECT_NE(message(high).find("roof"), std::string::npos);
  EXPECT_EQ(message(fromMarker(600, 400)), "");  // ends 5 m before the end wall at 1005 m
}

TEST(DroneFlight, FliesClearOfTheSteelSetsInAnArchedRoadway) {
  CoalRoadwaySpec spec;
  spec.section = "arched";
  spec.length = 200;
  spec.crosscuts = {100};
  const CoalRoadwayWorld world(spec, 4);
  const MotionTrack t = makeDroneFlight(world, fromMarker(0), kStart, 4);
  const RayCaster caster(world.mesh());
  double nearest = 1e9;
  for (double s = 8; s <= duration(t); s += 0.25) {
    const Eigen::Vector3d p = t.poseAt(at(t, s)).translation();
    ASSERT_TRUE(world.isFree(p.x(), p.y(), 0.5)) << s;
    for (double phi = 0; phi < 2 * M_PI; phi += M_PI / 8)
      for (double el : {-0.6, 0.0, 0.6, 1.2, 1.5707}) {
        const Eigen::Vector3d d(std::cos(el) * std::cos(phi), std::cos(el) * std::sin(phi), std::sin(el));
        const RayHit h = caster.cast(p.cast<float>(), d.cast<float>(), 0.0f, 1e4f);
        ASSERT_TRUE(h.hit);
        nearest = std::min(nearest, static_cast<double>(h.range));
      }
  }
  EXPECT_GT(nearest, 0.5);
}
