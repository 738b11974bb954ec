#include "tests/engine/amcl/test_world.hpp"

#include <cmath>
#include <limits>
#include <random>

namespace adit::amcl::test {

core::GridMap surveyedWithin(const core::GridMap& map, const Eigen::Vector2d& centre, double radius) {
  core::GridMap out = map;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const Eigen::Vector2d c(out.origin.x + (x + 0.5) * out.resolution, out.origin.y + (y + 0.5) * out.resolution);
      if ((c - centre).norm() > radius) out.at(x, y) = core::GridMap::kUnknown;
    }
  return out;
}

core::GridMap pillarMap(double res) {
  const int w = static_cast<int>(40 / res), h = static_cast<int>(30 / res);
  core::GridMap m(w, h, res, core::Pose2(0, 0, 0), 0);
  // Rock as a mapped mine shows it: a wall two cells thick, unknown behind it.
  auto rock = [&](double x0, double y0, double x1, double y1) {
    const int ax = static_cast<int>(x0 / res), ay = static_cast<int>(y0 / res);
    const int bx = static_cast<int>(x1 / res), by = static_cast<int>(y1 / res);
    for (int y = ay; y < by; ++y)
      for (int x = ax; x < bx; ++x)
        if (m.inside(x, y)) m.at(x, y) = (x < ax + 2 || x >= bx - 2 || y < ay + 2 || y >= by - 2) ? 100 : -1;
  };
  auto edge = [&](double x0, double y0, double x1, double y1) {  // the zone's edge: wall facing inwards
    for (int y = static_cast<int>(y0 / res); y < static_cast<int>(y1 / res); ++y)
      for (int x = static_cast<int>(x0 / res); x < static_cast<int>(x1 / res); ++x)
        if (m.inside(x, y)) m.at(x, y) = -1;
  };
  edge(0, 0, 40, 0.4), edge(0, 29.6, 40, 30), edge(0, 0, 0.4, 30), edge(39.6, 0, 40, 30);
  for (int x = 0; x < w; ++x)
    for (int y = 0; y < h; ++y) {
      const double wx = (x + 0.5) * res, wy = (y + 0.5) * res;
      const bool inRing =
          (wx >= 0.4 && wx < 0.5) || (wx >= 39.5 && wx < 39.6) || (wy >= 0.4 && wy < 0.5) || (wy >= 29.5 && wy < 29.6);
      if (inRing && wx >= 0.4 && wx < 39.6 && wy >= 0.4 && wy < 29.6) m.at(x, y) = 100;
    }
  // Pillars of different sizes, so that the zone has no symmetry.
  rock(6, 6, 14, 12), rock(20, 6, 26, 13), rock(31, 5, 35, 12);
  rock(6, 18, 12, 24), rock(18, 19, 27, 24), rock(32, 17, 35, 25);
  return m;
}

core::LaserScan2D renderScan(const LikelihoodField& field, const core::Pose2& laser, double noise, unsigned seed,
                             core::Stamp stamp) {
  core::LaserScan2D s;
  s.stamp = stamp;
  s.frame_id = "laser";
  s.angle_min = static_cast<float>(-135 * M_PI / 180);
  s.angle_increment = static_cast<float>(0.5 * M_PI / 180);
  s.angle_max = s.angle_min + 540 * s.angle_increment;
  s.range_min = 0.1f, s.range_max = 30.f;
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, noise);
  for (int i = 0; i <= 540; ++i) {
    const double a = laser.yaw + s.angle_min + i * s.angle_increment;
    const double r = field.castRay(laser.x, laser.y, a, 30.0);
    s.ranges.push_back(r >= 30.0 ? std::numeric_limits<float>::infinity() : static_cast<float>(r + g(rng)));
  }
  return s;
}

}  // namespace adit::amcl::test
