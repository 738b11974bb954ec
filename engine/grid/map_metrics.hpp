#pragma once
// Quality of a grid map against a truth map (from the simulator) or another map of the
// same resolution, in the truth's frame:
// * precision: share of the map's occupied cells with a truth wall within `tolerance`
//   cells (Chebyshev); recall: share of the truth's wall cells in the evaluated region with
//   a mapped wall within the tolerance;
// * wall distance: for every occupied map cell the distance to the nearest truth wall
//   cell (Euclidean distance transform, cell centres): mean, 95th percentile, max;
// * double walls: connected runs of mapped wall that stay roughly parallel to a truth
//   wall (distance spread below parallel_tolerance) between double_wall_min and
//   double_wall_max away from it, at least double_wall_length long, next to a truth
//   wall that the map also has (the one wall seen twice);
// * the Birk-Carpin acceptance index omega = agree / (agree + disagree) over the cells
//   both maps know (occupied vs free, cell by cell).
// A cell is occupied at >= occupied_thresh, free at <= free_thresh (percent / 100).
// Region "observed" (default): the truth walls within one cell of a cell the map knows
// (the part of the zone the vehicle saw); "all": every truth wall cell.

#include <string>
#include <vector>

#include "engine/core/grid_map.hpp"
#include "engine/core/params.hpp"

namespace adit::grid {

struct MetricsParams {
  std::string region = "observed";  ///< observed | all
  int tolerance = 1;                ///< [cells] for precision and recall
  double double_wall_min = 0.15;    ///< [m]
  double double_wall_max = 1.0;     ///< [m]
  double double_wall_length = 1.0;  ///< [m]
  double parallel_tolerance = 0.1;  ///< [m] spread (std) of the distance along a double wall
  double occupied_thresh = 0.65;
  double free_thresh = 0.25;

  template <class V>
  void visit(V& v) {
    v.field("region", region, {"", "truth walls evaluated", -1e300, 1e300, "observed|all"});
    v.field("tolerance", tolerance, {"cells", "precision / recall tolerance", 0, 10});
    v.field("double_wall_min", double_wall_min, {"m", "closest a second wall is counted", 0.01, 5});
    v.field("double_wall_max", double_wall_max, {"m", "farthest a second wall is counted", 0.05, 10});
    v.field("double_wall_length", double_wall_length, {"m", "shortest double wall", 0.1, 100});
    v.field("parallel_tolerance", parallel_tolerance, {"m", "distance spread along a double wall", 0.01, 2});
    v.field("occupied_thresh", occupied_thresh, {"", "occupied at or above", 0.5, 1});
    v.field("free_thresh", free_thresh, {"", "free at or below", 0, 0.5});
  }
};

struct DoubleWall {
  double x_min, y_min, x_max, y_max;  ///< [m] bounding box in the truth's frame
  double length = 0;                  ///< [m]
  double offset = 0;                  ///< [m] mean distance from the truth wall
};

struct MapMetrics {
  std::string region;
  std::size_t map_occupied = 0, map_free = 0;
  std::size_t truth_walls = 0;  ///< in the region
  double precision = 0, recall = 0;
  double wall_mean = 0, wall_p95 = 0, wall_max = 0;  ///< [m]
  std::vector<DoubleWall> double_walls;
  double double_wall_length = 0;  ///< [m] all of them
  std::size_t agree = 0, disagree = 0;
  double omega = 0;
  double resolution = 0;
};

/// Throws core::Error naming `mapName` when the resolutions differ or the origins are not
/// on each other's cell grid (align them first), or a map is empty.
MapMetrics compareMaps(const core::GridMap& map, const core::GridMap& truth, const MetricsParams& p,
                       const std::string& mapName = "map");

}  // namespace adit::grid
