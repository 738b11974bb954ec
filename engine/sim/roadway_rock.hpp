#pragma once
// The rock surface of the coal roadway: the roadway tube (rings of the section every
// 0.25 m, rough walls and roof, a flat floor), its two end walls, and the cross-cut
// stubs. A stub opens the roadway's wall and meets its roof in a groin vault on shared
// vertices, so the surface is closed: no ray from inside escapes.

#include "engine/sim/mesh.hpp"
#include "engine/sim/roadway_geometry.hpp"

namespace adit::sim {

TriangleMesh buildRoadwayRock(const RoadwayGeometry& geometry);

}  // namespace adit::sim
