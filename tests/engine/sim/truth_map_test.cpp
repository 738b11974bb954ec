#include "engine/sim/truth_map.hpp"

#include <gtest/gtest.h>

#include "engine/sim/room_and_pillar.hpp"

using namespace adit::sim;

TEST(TruthMap, PillarsAreWhereTheScenarioPutThem) {
  RoomAndPillarSpec s;
  s.wall_tilt_max_deg = 0;
  s.wall_roughness = 0;
  s.wall_spacing = 0.1;
  const RoomAndPillarWorld w(s, 1);
  const RayCaster rc(w.mesh());
  const adit::core::GridMap m = makeTruthMap(w, rc, TruthMapSpec{}, Eigen::Vector2d(30, 5.5));
  const auto cell = [&](double x, double y) {
    return m.at(static_cast<int>((x - m.origin.x) / m.resolution), static_cast<int>((y - m.origin.y) / m.resolution));
  };
  for (const auto& p : w.pillars()) {
    const Eigen::Vector2d c = p.center();
    EXPECT_EQ(cell(c.x(), c.y()), adit::core::GridMap::kUnknown);  // inside rock
    // Each face: occupied within a cell of the wall, free 0.3 m outside it.
    for (double t : {0.25, 0.5, 0.75}) {
      const double y = p.min().y() + t * p.sizes().y();
      bool wall = false;
      for (double dx = -0.1; dx <= 0.1; dx += 0.05) wall |= cell(p.min().x() + dx, y) == 100;
      EXPECT_TRUE(wall) << "west face of pillar at " << c.transpose();
      EXPECT_EQ(cell(p.min().x() - 0.3, y), 0);
      EXPECT_EQ(cell(p.max().x() + 0.3, y), 0);
    }
  }
  // Outside the zone is rock, never free.
  EXPECT_NE(cell(-0.5, 45), 0);
  EXPECT_NE(cell(60, 90.5), 0);
  // Free area: roughly the zone minus 20 pillars of 168 m^2.
  std::size_t freeCells = 0;
  for (auto v : m.cells) freeCells += v == 0;
  const double freeArea = static_cast<double>(freeCells) * m.resolution * m.resolution;
  EXPECT_NEAR(freeArea, 120.0 * 90.0 - 20 * 168.0, 150.0);
}
