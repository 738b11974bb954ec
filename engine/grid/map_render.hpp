#pragma once
// PNG renderings for reports (OpenCV): a grid map (free white, occupied black, unknown
// grey, uncertain cells in between) with a trajectory drawn on it, and a comparison of a
// map with its truth (truth walls blue under the map's walls, map walls off the truth red).

#include <string>
#include <vector>

#include "engine/core/grid_map.hpp"
#include "engine/core/pose.hpp"

namespace adit::grid {

/// Writes `pngPath` atomically; `path` in the map's frame [m] (may be empty). Throws
/// core::Error naming the file on failure.
void renderMap(const std::string& pngPath, const core::GridMap& map, const std::vector<Eigen::Vector2d>& path);

/// `map` on the truth's canvas: truth walls (blue), map walls within one cell of them
/// (black), other map walls (red), map free (white), unknown (grey).
void renderComparison(const std::string& pngPath, const core::GridMap& map, const core::GridMap& truth);

}  // namespace adit::grid
