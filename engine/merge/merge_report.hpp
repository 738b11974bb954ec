#pragma once
// Reports of a map update: diff.json (inputs, transform, correlation, refused or not and
// why, the change regions with polygon, area and bounding box, omega on the overlap
// outside the change, cleaning and merge counts, optional quality against a truth map),
// a few lines for a terminal, and a PNG of the merged map with the update's area tinted
// and each change region outlined dashed (as in the paper's figures).

#include <optional>
#include <string>

#include "engine/grid/map_metrics.hpp"
#include "engine/merge/map_merger.hpp"

namespace adit::merge {

struct MergeReport {
  std::string base_name, update_name;
  const core::GridMap* base = nullptr;
  const core::GridMap* update = nullptr;
  MergeParams params;
  const MergeResult* result = nullptr;
  std::string version, parent;            ///< the version the merge made ("" when refused)
  std::optional<grid::MapMetrics> truth;  ///< C against a truth map, when one was given
  std::string truth_name;
};

std::string mergeJson(const MergeReport& r);
std::string mergeSummary(const MergeReport& r);

/// Writes `pngPath` atomically: C (free white, walls black, unknown grey), B's observed
/// cells tinted blue, change regions outlined with a dashed red line.
void renderChanges(const std::string& pngPath, const MergeResult& r);

}  // namespace adit::merge
