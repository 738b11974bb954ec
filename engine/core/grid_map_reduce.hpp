#pragma once
// A grid map made smaller for display: each cell of the result covers factor x factor cells
// of the map and is occupied when any of them is (then free when any is free, else unknown),
// so that a one-cell wall stays visible when the map is drawn smaller than one screen pixel
// per cell. For pictures only; the map's own cells are what every measurement uses.

#include "engine/core/grid_map.hpp"

namespace adit::core {

/// `occupied` and `free` are the thresholds of map_server's trinary reading (65 and 25 on
/// 0..100). factor 1 returns the map as it is.
GridMap reducedForDisplay(const GridMap& map, int factor, int occupied = 65, int free = 25);

}  // namespace adit::core
