#include "engine/core/grid_map_reduce.hpp"

#include <algorithm>

namespace adit::core {

GridMap reducedForDisplay(const GridMap& map, int factor, int occupied, int free) {
  if (factor <= 1) return map;
  GridMap out((map.width + factor - 1) / factor, (map.height + factor - 1) / factor, map.resolution * factor,
              map.origin, GridMap::kUnknown);
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const std::int8_t c = map.at(x, y);
      std::int8_t& o = out.at(x / factor, y / factor);
      if (c >= occupied)
        o = 100;
      else if (c >= 0 && c <= free && o != 100)
        o = 0;
    }
  return out;
}

}  // namespace adit::core
