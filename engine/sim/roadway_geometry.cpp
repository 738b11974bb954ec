#include "engine/sim/roadway_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/core/angles.hpp"
#include "engine/sim/noise.hpp"

namespace adit::sim {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("coal roadway: " + message);
}

const CoalRoadwaySpec& validated(const CoalRoadwaySpec& s) {
  require(s.section == "rectangular" || s.section == "arched",
          "section must be \"rectangular\" or \"arched\", not \"" + s.section + "\"");
  require(s.length > 0, "length must be positive");
  require(s.width >= 2 && s.height >= 2, "width and height must be at least 2 m");
  require(s.end_run >= 1, "end_run must be at least 1 m");
  require(s.support_spacing > 0.1, "support_spacing must exceed 0.1 m");
  require(s.marker_spacing > 0, "marker_spacing must be positive");
  require(s.roughness >= 0 && s.roughness < 0.25, "roughness must be in [0, 0.25) m");
  require(s.curve_amplitude_deg >= 0 && s.curve_amplitude_deg <= 30, "curve_amplitude_deg must be in [0, 30]");
  require(s.grade_max_deg >= 0 && s.grade_max_deg <= 15, "grade_max_deg must be in [0, 15]");
  require(s.crosscut_length > 0, "crosscut_length must be positive");
  std::vector<double> cc = s.crosscuts;
  std::sort(cc.begin(), cc.end());
  for (std::size_t i = 0; i < cc.size(); ++i) {
    require(cc[i] >= s.width && cc[i] <= s.length - s.width,
            "crosscut at " + std::to_string(cc[i]) + " m must lie in [width, length - width]");
    require(i == 0 || cc[i] - cc[i - 1] >= s.width + 2, "crosscuts at " + std::to_string(cc[i - 1]) + " and " +
                                                            std::to_string(cc[i]) +
                                                            " m overlap (they must be width + 2 m apart)");
  }
  return s;
}
}  // namespace

RoadwayGeometry::RoadwayGeometry(const CoalRoadwaySpec& spec, std::uint64_t seed)
    : axis_(-validated(spec).end_run, spec.length + spec.end_run, spec.curve_amplitude_deg * core::kRadPerDeg,
            spec.grade_max_deg * core::kRadPerDeg, seed),
      section_(spec.section == "arched", spec.width, spec.height),
      roughness_(spec.roughness),
      seed_(seed) {
  std::vector<double> cc = spec.crosscuts;
  std::sort(cc.begin(), cc.end());
  for (std::size_t i = 0; i < cc.size(); ++i) crosscuts_.push_back({cc[i], i % 2 == 0 ? 1 : -1, spec.crosscut_length});
}

Eigen::Vector3d RoadwayGeometry::roadwayPoint(double s, double y, double z) const {
  return axis_.position(s) + y * axis_.left(s) + z * Eigen::Vector3d::UnitZ();
}

Eigen::Vector3d RoadwayGeometry::roadwayNormal(double s, const Eigen::Vector2d& n) const {
  return (n.x() * axis_.left(s) + n.y() * Eigen::Vector3d::UnitZ()).normalized();
}

Eigen::Vector3d RoadwayGeometry::stubPoint(const RoadwayCrosscut& c, double u, double v, double z) const {
  const double half = section_.width() / 2;
  const Eigen::Vector3d p = roadwayPoint(c.chainage + v, c.side * std::min(u, half), z);
  if (u <= half) return p;
  return p + c.side * (u - half) * axis_.left(c.chainage);
}

Eigen::Vector3d RoadwayGeometry::stubNormal(const RoadwayCrosscut& c, double v, const Eigen::Vector2d& n) const {
  Eigen::Vector3d along = Eigen::Vector3d::Zero();
  along.head<2>() = axis_.planarTangent(c.chainage + v);
  return (n.x() * along + n.y() * Eigen::Vector3d::UnitZ()).normalized();
}

double RoadwayGeometry::rockOffset(const Eigen::Vector3d& p) const {
  if (roughness_ <= 0) return 0;
  const double coarse = valueNoise3(p.x() / 0.5, p.y() / 0.5, p.z() / 0.5, hashCombine(seed_, 21));
  const double fine = valueNoise3(p.x() / 0.2, p.y() / 0.2, p.z() / 0.2, hashCombine(seed_, 22));
  return roughness_ * std::clamp(0.75 * coarse + 0.25 * fine, -1.0, 1.0);
}

Eigen::Vector2d RoadwayGeometry::stubLocal(const RoadwayCrosscut& c, const Eigen::Vector2d& q) const {
  const Eigen::Vector2d d = q - axis_.position(c.chainage).head<2>();
  return {c.side * d.dot(axis_.left(c.chainage).head<2>()), d.dot(axis_.planarTangent(c.chainage))};
}

}  // namespace adit::sim
