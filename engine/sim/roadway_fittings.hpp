#pragma once
// What is fixed to the coal roadway's rock: supports every support_spacing (U-steel arch
// sets for the arched section; for the rectangular one rows of roof-bolt plates, with a
// W-strap across every ~3 m), three cables on hooks at ~2.2 m and a 0.3 m pipe at 0.6 m
// along the right wall. Cross-cut stubs get supports too. All simple closed solids.

#include "engine/sim/coal_roadway.hpp"
#include "engine/sim/mesh.hpp"
#include "engine/sim/roadway_geometry.hpp"

namespace adit::sim {

void addRoadwayFittings(TriangleMesh& mesh, const RoadwayGeometry& geometry, const CoalRoadwaySpec& spec);

}  // namespace adit::sim
