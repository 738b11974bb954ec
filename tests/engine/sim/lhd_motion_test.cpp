#include "engine/sim/lhd_motion.hpp"

#include <gtest/gtest.h>

#include "engine/core/error.hpp"
#include "engine/sim/room_and_pillar.hpp"

using namespace adit::sim;

namespace {

const RoomAndPillarWorld& zone() {
  static const RoomAndPillarWorld w(RoomAndPillarSpec{}, 1);
  return w;
}

LhdMotion drive(const MissionSpec& m) {
  const auto ground = [](double x, double y) { return zone().baseFloorHeight(x, y); };
  return simulateLhd(LhdGeometry{}, m, zone(), ground, adit::core::Stamp::fromSeconds(10), "m.yaml");
}

double speedKmh(const MotionTrack& t, double at) {
  return t.velocityAt(t.startTime() + adit::core::Duration::fromSeconds(at)).head<2>().norm() * 3.6;
}

}  // namespace

TEST(LhdMotion, DrivesTheRouteAtThePapersSpeedsAndEndsAtItsLastWaypoint) {
  MissionSpec m;
  m.start = {20, 5.5, 0};
  LegSpec leg;
  leg.waypoints = {{91.5, 5.5}, {91.5, 40}};
  m.legs = {leg};
  const LhdMotion r = drive(m);
  const Eigen::Vector3d end = r.front.samples().back().translation();
  EXPECT_NEAR(end.x(), 91.5, 0.4);
  EXPECT_NEAR(end.y(), 40.0, 0.4);
  EXPECT_NEAR(speedKmh(r.front, 2.0 + 15.0), 8.5, 0.1);  // on the straight
  double slowest = 100;
  for (double t = 30; t < 60; t += 0.5) {
    const Eigen::Vector3d p = r.front.poseAt(r.front.startTime() + adit::core::Duration::fromSeconds(t)).translation();
    if (std::abs(p.x() - 91) < 2 && p.y() > 6 && p.y() < 20) slowest = std::min(slowest, speedKmh(r.front, t));
  }
  EXPECT_NEAR(slowest, 4.0, 0.3);  // in the turn
  for (double q : r.articulation) EXPECT_LE(std::abs(q), 42 * M_PI / 180 + 1e-9);
  EXPECT_NEAR(r.distance, 71.5 + 34.5 - (2 - M_PI / 2) * 6, 1.0);  // corner driven on a 6 m arc
}

TEST(LhdMotion, RearBodyTrailsThroughTheJointAndBodiesSitOnTheFloor) {
  MissionSpec m;
  m.start = {20, 5.5, 0};
  LegSpec leg;
  leg.waypoints = {{49.5, 5.5}, {49.5, 30}};
  m.legs = {leg};
  const LhdGeometry g;
  const LhdMotion r = drive(m);
  for (std::size_t i = 0; i < r.front.size(); i += 997) {
    const auto& F = r.front.samples()[i];
    const auto& R = r.rear.samples()[i];
    const Eigen::Vector2d jointF =
        F.translation().head<2>() - g.front_length * F.linear().col(0).head<2>().normalized();
    const Eigen::Vector2d jointR = R.translation().head<2>() + g.rear_length * R.linear().col(0).head<2>().normalized();
    EXPECT_LT((jointF - jointR).norm(), 0.02) << "sample " << i;
    EXPECT_NEAR(F.translation().z(), zone().baseFloorHeight(F.translation().x(), F.translation().y()), 1e-9);
    EXPECT_NEAR(adit::core::wrapAngle(adit::core::yawOf(R) - adit::core::yawOf(F)), r.articulation[i], 1e-6);
  }
}

TEST(LhdMotion, ReversingLeadsWithTheRearAxleAndWheelSlipSlowsTheTrueMotion) {
  MissionSpec m;
  m.start = {49.5, 20, 90};
  LegSpec push;
  push.mode = "loading";
  push.waypoints = {{49.5, 26}};
  push.speed_kmh = 2;
  push.slip = 0.5;
  LegSpec back;
  back.reverse = true;
  back.waypoints = {{49.5, 19}};
  m.legs = {push, back};
  const LhdMotion r = drive(m);
  EXPECT_NEAR(r.rear.samples().back().translation().y(), 19.0, 0.3);
  ASSERT_GE(r.modes.size(), 2u);
  EXPECT_EQ(r.modes.front().mode, "loading");
  EXPECT_EQ(r.modes.back().mode, "navigating");
  // While pushing, the wheels turn twice as fast as the vehicle moves.
  const double t = 8.0;
  const std::size_t i = static_cast<std::size_t>((t + 0.0) / r.front.dt());
  EXPECT_NEAR(r.wheel_speed[i] * 0.5 * 3.6, speedKmh(r.rear, t), 0.15);
}

TEST(LhdMotion, RouteThroughRockIsRejectedNamingTheLegAndPlace) {
  MissionSpec m;
  m.start = {20, 5.5, 0};
  LegSpec ok, bad;
  ok.waypoints = {{28.5, 5.5}};
  bad.waypoints = {{28.5, 26.5}, {40, 17}};  // straight through a pillar
  m.legs = {ok, bad};
  try {
    drive(m);
    FAIL();
  } catch (const adit::core::Error& e) {
    EXPECT_EQ(e.record(), "key 'vehicle.mission.legs[1]'");
    EXPECT_NE(e.reason().find("leaves free space"), std::string::npos) << e.what();
  }
}
