#include "engine/sim/ray_caster.hpp"

#include <gtest/gtest.h>

#include "engine/sim/mesh.hpp"

using namespace adit::sim;

namespace {
// A closed 10 m x 6 m x 4 m room centred at the origin.
TriangleMesh room() {
  TriangleMesh m;
  addBox(m, Eigen::Vector3f(0, 0, 2), Eigen::Vector3f(10, 6, 4), 0.f, Material::Rock);
  return m;
}
}  // namespace

TEST(RayCaster, RayHitsAKnownWallAtTheKnownRange) {
  const RayCaster rc(room());
  const RayHit h = rc.cast(Eigen::Vector3f(1, 0, 1), Eigen::Vector3f(1, 0, 0), 0.1f, 100.f);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range, 4.0f, 1e-5f);
  EXPECT_NEAR(h.normal.x(), -1.0f, 1e-6f);  // faces the ray origin
  const RayHit diag = rc.cast(Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(0, 0.6f, 0.8f), 0.1f, 100.f);
  ASSERT_TRUE(diag.hit);
  EXPECT_NEAR(diag.range, 3.0f / 0.8f, 1e-5f);  // ceiling at z = 4
}

TEST(RayCaster, RangeLimitsTurnHitsIntoMisses) {
  const RayCaster rc(room());
  EXPECT_FALSE(rc.cast(Eigen::Vector3f(1, 0, 1), Eigen::Vector3f(1, 0, 0), 0.1f, 3.9f).hit);
  EXPECT_FALSE(rc.cast(Eigen::Vector3f(4.95f, 0, 1), Eigen::Vector3f(1, 0, 0), 0.1f, 100.f).hit);
}

TEST(RayCaster, ParallelCastsEqualSingleCasts) {
  const RayCaster rc(room());
  std::vector<Eigen::Vector3f> o, d;
  for (int i = 0; i < 5000; ++i) {
    const float a = 0.001f * static_cast<float>(i) * 6.2831853f;
    o.emplace_back(0.5f, -0.5f, 1.5f);
    d.emplace_back(std::cos(a), std::sin(a), 0.1f * std::sin(3 * a));
    d.back().normalize();
  }
  std::vector<RayHit> hits;
  rc.castMany(o, d, 0.0f, 100.f, hits);
  ASSERT_EQ(hits.size(), d.size());
  for (std::size_t i = 0; i < d.size(); i += 97) {
    ASSERT_TRUE(hits[i].hit);
    EXPECT_EQ(hits[i].range, rc.cast(o[i], d[i], 0.0f, 100.f).range);
  }
}

TEST(SurfaceSampling, DensityGivesExpectedCountAndPointsLieOnTheSurface) {
  const TriangleMesh m = room();
  const SurfaceSample s = sampleSurface(m, 10.0, 1);
  const double expected = m.area() * 10.0;  // 2*(60+40+24)=248 m^2
  EXPECT_NEAR(m.area(), 248.0, 1e-3);
  EXPECT_NEAR(static_cast<double>(s.points.size()), expected, 4 * std::sqrt(expected));
  for (const auto& p : s.points) {
    const float dx = 5 - std::abs(p.x()), dy = 3 - std::abs(p.y()), dz = std::min(p.z(), 4 - p.z());
    EXPECT_LT(std::min({dx, dy, dz}), 1e-4f);
  }
}
