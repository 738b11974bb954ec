#pragma once
// The vehicle layers as nav2 costmap-filter masks, on the grid's geometry (same size,
// resolution and origin, yaw 0), with the filter-info parameters nav2's
// costmap_filter_info_server reads, so that a nav2 vehicle loads them unchanged:
//   keepout: trinary, 100 in a keepout zone, 0 elsewhere; type 0.
//   speed:   scale mode; 0 = no limit. Percent zones: value = 100 - percent, type 1, base
//            100, multiplier -1 (limit = 100 - value). Absolute zones: value = limit / 0.1
//            m/s, type 2, base 0, multiplier 0.1. One speed mask has one kind: a zone set
//            mixing percent and absolute zones is refused.

#include <string>

#include "engine/bundle/zones.hpp"
#include "engine/core/grid_map.hpp"

namespace adit::bundle {

struct FilterInfo {
  int type = 0;  ///< 0 keepout, 1 speed percent, 2 speed absolute
  double base = 0, multiplier = 1;
};

struct Masks {
  core::GridMap keepout, speed;
  FilterInfo keepout_info{0, 0, 1}, speed_info{1, 100, -1};
  bool has_keepout = false, has_speed = false;
};

/// Rasterises the zones onto `geometry`'s cells. Throws core::Error for a set mixing
/// percent and absolute speed zones. Where speed zones overlap, the lower limit wins.
Masks rasterise(const ZoneSet& zones, const core::GridMap& geometry);

/// The speed limit a mask value means under `info` (0: none), as a nav2 vehicle reads it.
double speedLimitOf(int maskValue, const FilterInfo& info);

/// Writes keepout_mask.yaml/.pgm, speed_mask.yaml/.png (those present) and filter_info.yaml
/// (costmap_filter_info_server parameters for both) into `dir`. Returns the files written.
std::vector<std::string> writeMasks(const std::string& dir, const Masks& m);

}  // namespace adit::bundle
