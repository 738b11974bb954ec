#include "engine/sim/room_and_pillar.hpp"

#include <gtest/gtest.h>

#include "engine/core/error.hpp"
#include "engine/sim/noise.hpp"
#include "engine/sim/ray_caster.hpp"

using namespace adit::sim;

namespace {

RoomAndPillarSpec straightWalls() {
  RoomAndPillarSpec s;
  s.wall_tilt_max_deg = 0;
  s.wall_roughness = 0;
  s.wall_spacing = 0.1;
  return s;
}

std::string errorOf(const RoomAndPillarSpec& s, int state = 0) {
  try {
    RoomAndPillarWorld w(s, 1, state, "zone.yaml");
  } catch (const adit::core::Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(RoomAndPillar, PillarsSitOnTheDocumentedGrid) {
  const RoomAndPillarWorld w(RoomAndPillarSpec{}, 1);
  // Defaults: 5 x 4 pillars of 14 m x 12 m, rooms 7 m, centred in the zone.
  ASSERT_EQ(w.pillars().size(), 20u);
  EXPECT_DOUBLE_EQ(w.pillars().front().min().x(), 11.0);
  EXPECT_DOUBLE_EQ(w.pillars().front().min().y(), 11.0);
  EXPECT_DOUBLE_EQ(w.pillars().back().max().x(), 109.0);
  EXPECT_DOUBLE_EQ(w.pillars().back().max().y(), 80.0);
  ASSERT_NE(w.heading("N3"), nullptr);
  EXPECT_DOUBLE_EQ(w.heading("N3")->face_centre.x(), 49.5);
  EXPECT_DOUBLE_EQ(w.heading("N3")->width, 7.0);
  EXPECT_TRUE(w.isFree(49.5, 45.5, 3.0));   // a crossing of rooms
  EXPECT_FALSE(w.isFree(18.0, 17.0, 0.0));  // inside the first pillar
}

TEST(RoomAndPillar, FloorRisesByTheConfiguredElevationAndCeilingStaysInItsBand) {
  const RoomAndPillarWorld w(RoomAndPillarSpec{}, 3);
  double lo = 1e9, hi = -1e9;
  for (double x = 0; x <= 120; x += 2)
    for (double y = 0; y <= 90; y += 2) {
      lo = std::min(lo, w.baseFloorHeight(x, y));
      hi = std::max(hi, w.baseFloorHeight(x, y));
      const double h = w.ceilingHeight(x, y) - w.baseFloorHeight(x, y);
      EXPECT_GT(h, 3.5 - 0.05);
      EXPECT_LT(h, 4.5 + 0.05);
    }
  EXPECT_NEAR(hi - lo, 4.0, 0.5);
}

TEST(RoomAndPillar, HorizontalRayHitsAStraightPillarWallAtItsDistance) {
  const RoomAndPillarWorld w(straightWalls(), 1);
  const RayCaster rc(w.mesh());
  // From the room between pillar columns 1 and 2 (x in [25, 32]) towards the east face of pillar 1 (x = 25).
  const double z = w.baseFloorHeight(29.0, 17.0) + 1.5;
  const RayHit h =
      rc.cast(Eigen::Vector3f(29.0f, 17.0f, static_cast<float>(z)), Eigen::Vector3f(-1, 0, 0), 0.1f, 100.f);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range, 4.0f, 0.1f);  // wall quantised to the 0.1 m plan grid
}

TEST(RoomAndPillar, MeshIsClosedSoNoRayFromOpenGroundEscapes) {
  const RoomAndPillarWorld w(RoomAndPillarSpec{}, 5);
  const RayCaster rc(w.mesh());
  Rng rng(9);
  int cast = 0;
  while (cast < 3000) {
    const double x = rng.uniform(0, 120), y = rng.uniform(0, 90);
    if (!w.isFree(x, y, 0.6)) continue;
    const double z = w.baseFloorHeight(x, y) + rng.uniform(0.3, 3.0);
    Eigen::Vector3f d(static_cast<float>(rng.gaussian()), static_cast<float>(rng.gaussian()),
                      static_cast<float>(rng.gaussian()));
    d.normalize();
    const RayHit h =
        rc.cast(Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)), d, 0.0f, 500.f);
    ASSERT_TRUE(h.hit) << "ray from " << x << ", " << y << ", " << z << " escaped";
    ++cast;
  }
}

TEST(RoomAndPillar, BlastOpensGroundBeyondTheFaceOnlyInTheAfterState) {
  RoomAndPillarSpec s;
  s.blasts = {{"N3", 8.0}};
  const RoomAndPillarWorld before(s, 1, 0), after(s, 1, 1);
  EXPECT_FALSE(before.isFree(49.5, 94.0, 0.5));
  EXPECT_TRUE(after.isFree(49.5, 94.0, 0.5));
  EXPECT_DOUBLE_EQ(after.heading("N3")->face_centre.y(), 98.0);
  EXPECT_FALSE(after.isFree(40.0, 94.0, 0.0));  // only the heading's width advances
}

TEST(RoomAndPillar, ImpossibleGeometryAndUnknownHeadingsAreNamed) {
  RoomAndPillarSpec big;
  big.pillar_x = 200;
  EXPECT_NE(errorOf(big).find("key 'world.room_and_pillar.pillar_x'"), std::string::npos) << errorOf(big);
  RoomAndPillarSpec blast;
  blast.blasts = {{"N3", 8}, {"Q9", 4}};
  EXPECT_NE(errorOf(blast).find("unknown heading 'Q9'"), std::string::npos) << errorOf(blast);
  EXPECT_NE(errorOf(blast).find("world.room_and_pillar.blasts[1].heading"), std::string::npos);
  RoomAndPillarSpec state;
  EXPECT_NE(errorOf(state, 2).find("world state 2 does not exist"), std::string::npos);
  RoomAndPillarSpec dump;
  dump.dump_point = {18, 17};
  EXPECT_NE(errorOf(dump).find("dump point is not in open ground"), std::string::npos);
}
