#pragma once
// Everything the coal roadway's mesh and queries are built from: the axis, the section,
// the cross-cut stubs, and the maps from section coordinates to the world.
//
// Roadway: (s, y, z) -> axis(s) + y left(s) + z up: vertical sections across the axis,
// so the floor is flat across each section. A cross-cut stub on `side` of chainage c
// uses (u, v, z): u across the roadway from its axis towards the stub, v along the
// roadway. Over the roadway (u <= width/2) it is the roadway's own map at s = c + v,
// beyond it the stub runs straight along side * left(c); so where the stub's vault meets
// the roadway's roof both maps give the same points.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/sim/coal_roadway.hpp"
#include "engine/sim/roadway_axis.hpp"
#include "engine/sim/roadway_section.hpp"

namespace adit::sim {

struct RoadwayCrosscut {
  double chainage = 0;  ///< [m] where its centre line leaves the roadway axis
  int side = 1;         ///< +1 left, -1 right
  double length = 15;   ///< [m] beyond the roadway wall
};

class RoadwayGeometry {
 public:
  /// Validates the spec (std::invalid_argument naming the field).
  RoadwayGeometry(const CoalRoadwaySpec& spec, std::uint64_t seed);

  const RoadwayAxis& axis() const { return axis_; }
  const RoadwaySection& section() const { return section_; }
  const std::vector<RoadwayCrosscut>& crosscuts() const { return crosscuts_; }
  double begin() const { return axis_.begin(); }  ///< chainage of the first end wall
  double end() const { return axis_.end(); }      ///< chainage of the last end wall
  std::uint64_t seed() const { return seed_; }

  Eigen::Vector3d roadwayPoint(double s, double y, double z) const;
  Eigen::Vector3d roadwayNormal(double s, const Eigen::Vector2d& n) const;
  Eigen::Vector3d stubPoint(const RoadwayCrosscut& c, double u, double v, double z) const;
  Eigen::Vector3d stubNormal(const RoadwayCrosscut& c, double v, const Eigen::Vector2d& n) const;
  /// Displacement of the rock surface at p along its outward normal [m], |.| <= roughness.
  double rockOffset(const Eigen::Vector3d& p) const;

  /// Planar position in a stub's straight frame: u across the roadway towards the stub, v along it.
  Eigen::Vector2d stubLocal(const RoadwayCrosscut& c, const Eigen::Vector2d& q) const;

 private:
  RoadwayAxis axis_;
  RoadwaySection section_;
  std::vector<RoadwayCrosscut> crosscuts_;
  double roughness_;
  std::uint64_t seed_;
};

}  // namespace adit::sim
