#include "engine/sim/coal_roadway.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/sim/roadway_fittings.hpp"
#include "engine/sim/roadway_geometry.hpp"
#include "engine/sim/roadway_rock.hpp"

namespace adit::sim {
namespace {

Eigen::AlignedBox2d freeSpaceExtent(const RoadwayGeometry& g) {
  Eigen::AlignedBox2d box;
  const double half = g.section().width() / 2;
  const auto n = static_cast<int>(std::ceil(g.end() - g.begin()));
  for (int i = 0; i <= n; ++i) {
    const double s = g.begin() + (g.end() - g.begin()) * i / n;
    for (double y : {-half, half}) box.extend(g.roadwayPoint(s, y, 0).head<2>());
  }
  for (const auto& c : g.crosscuts())
    for (double v : {-half, half}) box.extend(g.stubPoint(c, half + c.length, v, 0).head<2>());
  return box;
}

std::string markerId(double d) {
  std::ostringstream s;
  s << "M";
  if (std::abs(d - std::round(d)) < 1e-9)
    s << static_cast<long long>(std::llround(d));
  else
    s << d;
  return s.str();
}

}  // namespace

CoalRoadwayWorld::CoalRoadwayWorld(const CoalRoadwaySpec& spec, std::uint64_t seed)
    : spec_(spec), geometry_(std::make_shared<const RoadwayGeometry>(spec, seed)) {
  mesh_ = buildRoadwayRock(*geometry_);
  addRoadwayFittings(mesh_, *geometry_, spec_);
  extent_ = freeSpaceExtent(*geometry_);
}

double CoalRoadwayWorld::floorHeight(double x, double y) const {
  const Eigen::Vector2d q(x, y);
  const double half = spec_.width / 2;
  for (const auto& c : geometry_->crosscuts()) {
    const Eigen::Vector2d uv = geometry_->stubLocal(c, q);
    // A stub's floor continues the roadway floor along its opening (it slopes with the grade).
    if (uv.x() > half && uv.x() <= half + c.length + 1 && std::abs(uv.y()) <= half + 1)
      return geometry_->axis().position(c.chainage + std::clamp(uv.y(), -half, half)).z();
  }
  return geometry_->axis().position(geometry_->axis().project(q).s).z();
}

bool CoalRoadwayWorld::isFree(double x, double y, double clearance) const {
  const Eigen::Vector2d q(x, y);
  const double c = std::max(clearance, 0.0), half = spec_.width / 2;
  const RoadwayAxis::Projection p = geometry_->axis().project(q);
  if (p.beyond == 0 && p.s >= geometry_->begin() + c && p.s <= geometry_->end() - c && std::abs(p.lateral) <= half - c)
    return true;
  for (const auto& cc : geometry_->crosscuts()) {
    const Eigen::Vector2d uv = geometry_->stubLocal(cc, q);
    if (uv.x() >= 0 && uv.x() <= half + cc.length - c && std::abs(uv.y()) <= half - c) return true;
  }
  return false;
}

std::vector<Marker> CoalRoadwayWorld::markers() const {
  std::vector<Marker> out;
  for (int k = 0;; ++k) {
    const double d = spec_.marker_spacing * k;
    if (d > spec_.length + 1e-9) break;
    out.push_back({markerId(d), geometry_->axis().position(d), d});
  }
  return out;
}

CoalRoadwayWorld::AxisPoint CoalRoadwayWorld::axisAt(double s) const {
  const RoadwayAxis& a = geometry_->axis();
  return {a.position(s), a.tangent(s), a.left(s)};
}

double CoalRoadwayWorld::roofHeight(double lateral) const { return geometry_->section().roofAt(lateral); }

}  // namespace adit::sim
