#pragma once
// What a map update changed, and whether the two maps agree where nothing changed.
// Changed cells are the cells B knows whose state (free / occupied) differs from A's,
// including ground A did not know. Changes thinner than open_size cells (a wall seen one
// cell off, speckle) are noise, not a region: a region is grown from the parts of the
// change that survive a morphological opening, and kept when it covers min_area. Each
// region is reported as its outline polygon (cell centres, world metres), its area, its
// bounding box and what changed in it. On the cells both maps know, except those within
// omega_margin of a region's new ground (A unknown, B free: what a blast opens, next to
// which the old face changes), the Birk-Carpin acceptance index omega = agree / (agree +
// disagree) says whether the alignment is good: a low omega there is a bad alignment, not
// a blast (a misaligned B puts walls into A's free space, away from any new ground).
// Free cells dominate that index on room-and-pillar maps (0.998 aligned, still 0.99 one
// metre off), so the same index is also taken on the wall cells only (a cell either map
// has occupied; it agrees when the other map has a wall within wall_tolerance cells):
// wall_omega, which is what refuses a bad alignment.

#include <vector>

#include "engine/core/grid_map.hpp"
#include "engine/merge/cell_class.hpp"

namespace adit::merge {

struct ChangeRegion {
  std::vector<Eigen::Vector2d> polygon;               ///< [m] outline, counter-clockwise or as traced
  double area = 0;                                    ///< [m^2] changed cells in the region
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;  ///< [m] bounding box
  std::size_t new_free = 0;                           ///< cells unknown in A, free now (new ground)
  std::size_t opened = 0;                             ///< cells occupied in A, free now (rock blasted away)
  std::size_t new_walls = 0;                          ///< cells free or unknown in A, occupied now
};

struct MapDiff {
  std::vector<ChangeRegion> regions;
  double changed_area = 0;        ///< [m^2] all regions
  std::size_t changed_cells = 0;  ///< before the noise filter
  std::size_t overlap_agree = 0, overlap_disagree = 0;
  double overlap_omega = 0;  ///< 0 when there is no overlap
  std::size_t wall_agree = 0, wall_disagree = 0;
  double wall_omega = 0;                  ///< omega on the wall cells, with wall_tolerance (0 without walls)
  std::vector<std::uint8_t> region_mask;  ///< 1 for cells in a region, row-major on the maps' frame
};

/// a, b on the same frame (b = the cleaned update, unknown where it did not observe).
MapDiff diffMaps(const core::GridMap& a, const core::GridMap& b, const DiffParams& p, const CellClassifier& cls);

}  // namespace adit::merge
