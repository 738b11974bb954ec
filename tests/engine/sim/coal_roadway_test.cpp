#include "engine/sim/coal_roadway.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>

#include "engine/core/angles.hpp"
#include "engine/core/params.hpp"
#include "engine/sim/noise.hpp"
#include "engine/sim/ray_caster.hpp"

using namespace adit::sim;

namespace {

// Built once: the default 1000 m rectangular roadway, and a shorter arched one.
struct Roadway {
  CoalRoadwayWorld world;
  RayCaster caster;
  Roadway(const CoalRoadwaySpec& spec, std::uint64_t seed) : world(spec, seed), caster(world.mesh()) {}
};

const Roadway& rectangular() {
  static const Roadway r(CoalRoadwaySpec{}, 7);
  return r;
}

const Roadway& arched() {
  static const Roadway r = [] {
    CoalRoadwaySpec s;
    s.section = "arched";
    s.length = 300;
    s.crosscuts = {100, 200};
    return Roadway(s, 8);
  }();
  return r;
}

Eigen::Vector3f f(const Eigen::Vector3d& v) { return v.cast<float>(); }

RayHit cast(const Roadway& r, const Eigen::Vector3d& o, const Eigen::Vector3d& d, float maxRange = 5000.f) {
  return r.caster.cast(f(o), f(d.normalized()), 0.0f, maxRange);
}

Eigen::Vector3d up() { return Eigen::Vector3d::UnitZ(); }

// 360 horizontal ranges at 1.5 m above the floor on the axis at chainage s.
std::vector<double> rangeProfile(const Roadway& r, double s) {
  const auto a = r.world.axisAt(s);
  const Eigen::Vector3d o = a.position + 1.5 * up();
  const Eigen::Vector3d fwd = Eigen::Vector3d(a.tangent.x(), a.tangent.y(), 0).normalized();
  std::vector<double> out;
  for (int i = 0; i < 360; ++i) {
    const double phi = i * adit::core::kRadPerDeg;
    const RayHit h = cast(r, o, std::cos(phi) * fwd + std::sin(phi) * a.left);
    out.push_back(h.hit ? h.range : 1e4);
  }
  return out;
}

// A point in the cross-cut stub at chainage c on `side`: u across the roadway from its axis,
// v along it, z above the floor. The stub runs straight along side * left(c) beyond the wall.
Eigen::Vector3d stubPoint(const CoalRoadwayWorld& w, double c, double side, double u, double v, double z) {
  const auto a = w.axisAt(c + v);
  const double inside = std::min(u, w.spec().width / 2);
  return a.position + side * inside * a.left + side * (u - inside) * w.axisAt(c).left + z * up();
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

std::vector<double> absDiff(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d;
  for (std::size_t i = 0; i < a.size(); ++i) d.push_back(std::abs(a[i] - b[i]));
  return d;
}

}  // namespace

TEST(CoalRoadway, AxisStartsAtTheOriginHeadingPlusXAndCurvesGently) {
  const auto& w = rectangular().world;
  const auto a0 = w.axisAt(0);
  EXPECT_LT(a0.position.norm(), 1e-12);
  EXPECT_NEAR(std::atan2(a0.tangent.y(), a0.tangent.x()), 0.0, 1e-12);
  double maxHeading = 0, maxGrade = 0, maxCurvature = 0;
  for (double s = -5; s <= 1005; s += 0.5) {
    const auto a = w.axisAt(s);
    EXPECT_NEAR(a.tangent.norm(), 1.0, 1e-12);
    EXPECT_NEAR(a.left.norm(), 1.0, 1e-12);
    EXPECT_NEAR(a.left.z(), 0.0, 1e-12);
    EXPECT_NEAR(a.left.dot(a.tangent), 0.0, 1e-12);
    maxHeading = std::max(maxHeading, std::abs(std::atan2(a.tangent.y(), a.tangent.x())));
    maxGrade = std::max(maxGrade, std::abs(std::asin(a.tangent.z())));
    maxCurvature = std::max(maxCurvature, (w.axisAt(s + 0.5).tangent - a.tangent).norm() / 0.5);
  }
  EXPECT_LE(maxHeading, 8 * adit::core::kRadPerDeg * 1.001);
  EXPECT_GT(maxHeading, 6 * adit::core::kRadPerDeg);  // the curves are really there
  EXPECT_LE(maxGrade, 3 * adit::core::kRadPerDeg * 1.001);
  EXPECT_LT(maxCurvature, 1.0 / 100);  // radius of curvature above 100 m
}

TEST(CoalRoadway, MarkersEvery100mSitOnTheAxisAtTheirArcLength) {
  const auto& w = rectangular().world;
  const std::vector<Marker> markers = w.markers();
  ASSERT_EQ(markers.size(), 11u);
  double arc = 0, s = 0;
  Eigen::Vector3d prev = w.axisAt(0).position;
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const Marker& m = markers[i];
    EXPECT_EQ(m.id, "M" + std::to_string(100 * i));
    EXPECT_DOUBLE_EQ(m.distance_m, 100.0 * static_cast<double>(i));
    for (; s < m.distance_m - 1e-9; s += 0.05) {  // polyline every 5 cm
      const Eigen::Vector3d p = w.axisAt(s + 0.05).position;
      arc += (p - prev).norm();
      prev = p;
    }
    EXPECT_NEAR(arc, m.distance_m, 1e-6 * std::max(1.0, m.distance_m)) << m.id;
    EXPECT_LT((m.position - w.axisAt(m.distance_m).position).norm(), 1e-9) << m.id;
    EXPECT_NEAR(w.floorHeight(m.position.x(), m.position.y()), m.position.z(), 1e-6) << m.id;
  }
  // The curves make the roadway end well short of 1000 m along x and off the x axis.
  EXPECT_LT(markers.back().position.x(), 999.0);
}

TEST(CoalRoadway, HorizontalRaysHitTheSideWallsAtHalfTheWidthAndTheRoofAtTheHeight) {
  const auto& r = rectangular();
  const double tol = 0.03 + 0.01;  // roughness, plus the section's facets
  for (double s : {50.0, 333.0, 612.0, 901.0}) {
    const auto a = r.world.axisAt(s);
    const Eigen::Vector3d o = a.position + 1.5 * up();
    for (double side : {1.0, -1.0}) {
      const RayHit h = cast(r, o, side * a.left);
      ASSERT_TRUE(h.hit);
      EXPECT_NEAR(h.range, 2.5, tol) << "s " << s << " side " << side;
      EXPECT_EQ(h.material, Material::Rock);
    }
    const RayHit roof = cast(r, o, up());
    ASSERT_TRUE(roof.hit);
    EXPECT_NEAR(roof.range, 3.5 - 1.5, tol + 0.02) << "s " << s;  // bolt plates stand 0.02 m proud
    const RayHit floor = cast(r, o, -up());
    ASSERT_TRUE(floor.hit);
    EXPECT_NEAR(floor.range, 1.5, 1e-3);  // the floor is flat
    EXPECT_EQ(floor.material, Material::Floor);
  }
}

TEST(CoalRoadway, ArchedSectionHasWallsArchCrownAndSteelSets) {
  const auto& r = arched();
  for (double s : {30.1, 151.1, 260.1}) {  // between steel sets (at n + 0.5 m), off the ring vertices
    const auto a = r.world.axisAt(s);
    const Eigen::Vector3d o = a.position + 1.5 * up();
    for (double side : {1.0, -1.0}) {
      const RayHit h = cast(r, o, side * a.left);
      ASSERT_TRUE(h.hit);
      EXPECT_NEAR(h.range, 2.5, 0.04);
    }
    const RayHit crown = cast(r, a.position + 0.5 * up(), up());
    ASSERT_TRUE(crown.hit);
    EXPECT_NEAR(crown.range, 3.0, 0.04);
    // Along a set: its leg stands 0.13 m proud of the wall, its arch below the crown.
    const auto b = r.world.axisAt(std::floor(s) + 0.5);
    const RayHit leg = cast(r, b.position + 1.5 * up(), b.left);
    ASSERT_TRUE(leg.hit);
    EXPECT_EQ(leg.material, Material::Steel);
    EXPECT_NEAR(leg.range, 2.5 - 0.13, 0.04);
    const RayHit arch = cast(r, b.position + 0.5 * up(), up());
    ASSERT_TRUE(arch.hit);
    EXPECT_EQ(arch.material, Material::Steel);
    EXPECT_NEAR(arch.range, 3.0 - 0.13, 0.04);
  }
  EXPECT_NEAR(r.world.roofHeight(0), 3.5, 1e-12);
  EXPECT_NEAR(r.world.roofHeight(2.5), 2.5, 1e-12);
}

TEST(CoalRoadway, CrosscutsOpenTheWallAlternatingSidesAndEndAfter15m) {
  const auto& r = rectangular();
  const double expected[] = {1, -1, 1};  // left, right, left
  const double chainage[] = {150, 420, 730};
  for (int i = 0; i < 3; ++i) {
    const auto a = r.world.axisAt(chainage[i]);
    const Eigen::Vector3d o = a.position + 1.5 * up();
    const RayHit open = cast(r, o, expected[i] * a.left);
    ASSERT_TRUE(open.hit);
    EXPECT_NEAR(open.range, 2.5 + 15, 0.1) << chainage[i];
    const RayHit wall = cast(r, o, -expected[i] * a.left);
    ASSERT_TRUE(wall.hit);
    EXPECT_NEAR(wall.range, 2.5, 0.04) << chainage[i];
    const Eigen::Vector3d inStub = a.position + expected[i] * 10 * a.left;
    EXPECT_TRUE(r.world.isFree(inStub.x(), inStub.y(), 1.0)) << chainage[i];
    const Eigen::Vector3d pastEnd = a.position + expected[i] * 18.5 * a.left;
    EXPECT_FALSE(r.world.isFree(pastEnd.x(), pastEnd.y(), 0.0)) << chainage[i];
    // The stub's floor continues the roadway's floor.
    const RayHit down = cast(r, inStub + 1.0 * up(), -up());
    ASSERT_TRUE(down.hit);
    EXPECT_NEAR(down.range, 1.0 + inStub.z() - r.world.floorHeight(inStub.x(), inStub.y()), 0.02);
  }
}

TEST(CoalRoadway, RaysFromRandomInteriorPointsAllHitSomething) {
  for (const Roadway* r : {&rectangular(), &arched()}) {
    const auto& w = r->world;
    Rng rng(99);
    int misses = 0, cast_count = 0;
    const auto shoot = [&](const Eigen::Vector3d& o) {
      for (int k = 0; k < 5; ++k) {
        const Eigen::Vector3d d(rng.gaussian(), rng.gaussian(), rng.gaussian());
        ++cast_count;
        if (!cast(*r, o, d, 1e5f).hit) ++misses;
      }
    };
    for (int i = 0; i < 200; ++i) {  // in the roadway, end runs included
      const double s = rng.uniform(-4.5, w.length() + 4.5);
      const double y = rng.uniform(-2.2, 2.2);
      const auto a = w.axisAt(s);
      const double z = rng.uniform(0.1, w.roofHeight(y) - 0.2);
      shoot(a.position + y * a.left + z * up());
    }
    const auto& cc = w.spec().crosscuts;  // in the cross-cut stubs and their vaults (sides alternate)
    for (std::size_t j = 0; j < cc.size(); ++j)
      for (int i = 0; i < 40; ++i) {
        const double v = rng.uniform(-2.3, 2.3), u = rng.uniform(0, 17.4);
        const double z = rng.uniform(0.1, w.roofHeight(v) - 0.1);
        shoot(stubPoint(w, cc[j], j % 2 == 0 ? 1 : -1, u, v, z));
      }
    EXPECT_EQ(misses, 0) << w.spec().section << ": " << misses << " of " << cast_count << " rays escaped";
  }
}

TEST(CoalRoadway, EndWallsCloseTheRoadwayBeyondTheFirstAndLastMarker) {
  for (const Roadway* r : {&rectangular(), &arched()}) {
    const auto& w = r->world;
    const double run = w.spec().end_run;
    for (double s : {-run + 2.0, w.length() + run - 2.0}) {
      const auto a = w.axisAt(s);
      const double dir = s < 0 ? -1 : 1;
      const RayHit h = cast(*r, a.position + 1.5 * up(), dir * Eigen::Vector3d(a.tangent.x(), a.tangent.y(), 0));
      ASSERT_TRUE(h.hit);
      EXPECT_NEAR(h.range, 2.0, 0.05) << w.spec().section << " s " << s;
      const Eigen::Vector3d beyond = w.axisAt(s + dir * 2.5).position;
      EXPECT_FALSE(w.isFree(beyond.x(), beyond.y(), 0.0));
      EXPECT_TRUE(w.isFree(a.position.x(), a.position.y(), 1.5));
    }
  }
}

TEST(CoalRoadway, IsFreeInsideTheSectionWithClearanceOnly) {
  const auto& w = rectangular().world;
  for (double s : {10.0, 300.0, 555.5, 990.0}) {
    const auto a = w.axisAt(s);
    const auto at = [&](double y) { return Eigen::Vector3d(a.position + y * a.left); };
    EXPECT_TRUE(w.isFree(at(0).x(), at(0).y(), 2.4));
    EXPECT_FALSE(w.isFree(at(0).x(), at(0).y(), 2.6));
    EXPECT_TRUE(w.isFree(at(1.9).x(), at(1.9).y(), 0.5));
    EXPECT_FALSE(w.isFree(at(2.1).x(), at(2.1).y(), 0.5));
    EXPECT_FALSE(w.isFree(at(-2.6).x(), at(-2.6).y(), 0.0));
    EXPECT_FALSE(w.isFree(at(8).x(), at(8).y(), 0.0));
  }
  const auto box = w.extent();
  EXPECT_LT(box.min().x(), -4.0);
  EXPECT_GT(box.max().x(), 950.0);
  for (const auto& m : w.markers()) EXPECT_TRUE(box.contains(m.position.head<2>()));
}

TEST(CoalRoadway, FloorIsFlatAcrossTheSectionAtTheAxisHeight) {
  const auto& r = rectangular();
  for (double s : {20.0, 250.0, 640.0, 980.0}) {
    const auto a = r.world.axisAt(s);
    for (double y : {-1.0, 0.0, 1.2, 2.3}) {
      const Eigen::Vector3d p = a.position + y * a.left;
      EXPECT_NEAR(r.world.floorHeight(p.x(), p.y()), a.position.z(), 1e-6);
      const RayHit h = cast(r, p + 1.0 * up(), -up());
      ASSERT_TRUE(h.hit);
      EXPECT_NEAR(h.range, 1.0, 2e-3);  // floor triangles are exact, float rounding only
    }
  }
}

TEST(CoalRoadway, DegenerateAlongItsAxisExceptAtCrosscuts) {
  const auto& r = rectangular();
  // Two scans 1 m apart in a stretch 120 m from the nearest cross-cut look nearly the same ...
  const std::vector<double> a = rangeProfile(r, 300), b = rangeProfile(r, 301);
  const std::vector<double> same = absDiff(a, b);
  // ... while a scan at a cross-cut differs from one 20 m before it.
  const std::vector<double> c = rangeProfile(r, 420), d = rangeProfile(r, 400);
  const std::vector<double> differ = absDiff(c, d);
  const double sameMedian = quantile(same, 0.5), same90 = quantile(same, 0.9);
  RecordProperty("median_range_difference_1m_apart", std::to_string(sameMedian));
  RecordProperty("p90_range_difference_1m_apart", std::to_string(same90));
  EXPECT_LT(sameMedian, 0.03);
  EXPECT_LT(same90, 0.15);
  EXPECT_GT(quantile(differ, 0.75), 1.0);
}

TEST(CoalRoadway, MeshHasRockFloorSupportsCablesAndPipeAndStaysSmall) {
  const auto& m = rectangular().world.mesh();
  EXPECT_LT(m.size(), 1500000u);
  EXPECT_EQ(m.materials.size(), m.triangles.size());
  std::set<Material> seen(m.materials.begin(), m.materials.end());
  for (Material x : {Material::Rock, Material::Floor, Material::Steel, Material::Cable, Material::Pipe})
    EXPECT_TRUE(seen.count(x)) << static_cast<int>(x);
  for (const auto& t : m.triangles)
    for (int i = 0; i < 3; ++i) ASSERT_LT(static_cast<std::size_t>(t[i]), m.vertices.size());
  EXPECT_EQ(rectangular().world.kind(), "coal_roadway");
}

TEST(CoalRoadway, MeshIsClosedEveryEdgeSharedByExactlyTwoTriangles) {
  for (const Roadway* r : {&rectangular(), &arched()}) {
    const auto& m = r->world.mesh();
    std::vector<std::uint64_t> edges;
    edges.reserve(3 * m.size());
    for (const auto& t : m.triangles)
      for (int i = 0; i < 3; ++i) {
        const auto a = static_cast<std::uint64_t>(std::min(t[i], t[(i + 1) % 3]));
        const auto b = static_cast<std::uint64_t>(std::max(t[i], t[(i + 1) % 3]));
        edges.push_back(a << 32 | b);
      }
    std::sort(edges.begin(), edges.end());
    std::size_t bad = 0;
    for (std::size_t i = 0; i < edges.size();) {
      std::size_t j = i;
      while (j < edges.size() && edges[j] == edges[i]) ++j;
      bad += j - i != 2;
      i = j;
    }
    EXPECT_EQ(bad, 0u) << r->world.spec().section << ": edges not shared by exactly two triangles";
    for (const auto& t : m.triangles) {
      const Eigen::Vector3f &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
      ASSERT_GT((b - a).cross(c - a).norm(), 1e-8f) << "degenerate triangle";
    }
  }
}

TEST(CoalRoadway, SameSeedSameRoadwayOtherSeedOtherRoadway) {
  CoalRoadwaySpec s;
  s.length = 60;
  s.crosscuts = {30};
  const CoalRoadwayWorld a(s, 5), b(s, 5), c(s, 6);
  ASSERT_EQ(a.mesh().vertices.size(), b.mesh().vertices.size());
  EXPECT_TRUE(std::equal(a.mesh().vertices.begin(), a.mesh().vertices.end(), b.mesh().vertices.begin()));
  EXPECT_GT((a.axisAt(60).position - c.axisAt(60).position).norm(), 1e-3);
}

TEST(CoalRoadway, RejectsInconsistentSpecsWithClearMessages) {
  const auto message = [](CoalRoadwaySpec s) {
    try {
      CoalRoadwayWorld w(s, 1);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CoalRoadwaySpec s;
  s.length = 100;
  s.crosscuts = {};
  s.section = "oval";
  EXPECT_NE(message(s).find("section"), std::string::npos);
  s.section = "arched";
  s.crosscuts = {99};
  EXPECT_NE(message(s).find("crosscut at 99"), std::string::npos);
  s.crosscuts = {40, 44};
  EXPECT_NE(message(s).find("overlap"), std::string::npos);
}

TEST(CoalRoadway, SpecLoadsFromYamlWithUnitsAndRanges) {
  const auto spec = adit::core::loadParamsString<CoalRoadwaySpec>(
      "length: 300\nsection: arched\ncrosscuts: [100, 200]\nroughness: 0.05\n");
  EXPECT_EQ(spec.section, "arched");
  EXPECT_DOUBLE_EQ(spec.length, 300);
  EXPECT_EQ(spec.crosscuts, (std::vector<double>{100, 200}));
  const std::string yaml = adit::core::paramsToYaml(CoalRoadwaySpec{});
  for (const char* key : {"length", "section", "width", "height", "curve_amplitude_deg", "grade_max_deg",
                          "support_spacing", "cables", "pipes", "crosscuts", "roughness", "marker_spacing"})
    EXPECT_NE(yaml.find(key), std::string::npos) << key;
  EXPECT_ANY_THROW(adit::core::loadParamsString<CoalRoadwaySpec>("width: 50\n"));
}
