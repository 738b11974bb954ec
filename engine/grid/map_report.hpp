#pragma once
// Reports of `adit mapcheck`: the metrics as JSON for machines, a Markdown table for
// people, a few lines for a terminal; written atomically into a folder together with the
// comparison PNG.

#include <string>

#include "engine/core/grid_map.hpp"
#include "engine/grid/map_metrics.hpp"

namespace adit::grid {

struct MapCheckReport {
  std::string map_name, truth_name;
  MetricsParams params;
  MapMetrics metrics;
};

std::string mapCheckJson(const MapCheckReport& r);
std::string mapCheckMarkdown(const MapCheckReport& r);
std::string mapCheckSummary(const MapCheckReport& r);

/// Creates `dir` and writes mapcheck.json, mapcheck.md and comparison.png.
void writeMapCheck(const std::string& dir, const MapCheckReport& r, const core::GridMap& map,
                   const core::GridMap& truth);

}  // namespace adit::grid
