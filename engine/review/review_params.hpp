#pragma once
// The thresholds of the automatic findings of a map review, with their defaults (a grid of
// 5 cm cells in an underground mine: roadways several metres wide, walls rough by a few
// centimetres).

#include "engine/core/params.hpp"

namespace adit::review {

struct ReviewParams {
  double occupied_thresh = 0.65;  ///< a cell is occupied at or above
  double free_thresh = 0.25;      ///< free at or below

  // Isolated occupied speckle: phantom obstacles a planner would stop for.
  int speckle_max_cells = 3;       ///< [cells] an occupied component this small, free around
  double speckle_cluster_m = 1.0;  ///< [m] speckle closer than this is one finding

  // Unknown holes inside free space.
  double hole_min_area = 0.25;      ///< [m^2]
  double hole_blocking_area = 2.0;  ///< [m^2] a hole this large blocks the sign-off
  double hole_free_border = 0.9;    ///< share of the hole's border that is free

  // Free space leaking behind a wall (beams through gaps, see-through).
  double leak_min_area = 0.1;  ///< [m^2]
  double leak_wall_max = 0.3;  ///< [m] the wall between it and the open space is at most this thick

  // Double walls: one wall seen twice, a thin sliver between two parallel walls.
  double double_wall_min = 0.15;      ///< [m] narrowest gap counted
  double double_wall_max = 1.0;       ///< [m] widest gap counted
  double double_wall_length = 1.0;    ///< [m] shortest double wall
  double double_wall_elongation = 3;  ///< the sliver's length over its width, at least

  // The grid against the 3D map's wall band at the 2D LiDARs' height.
  double band_half_height = 0.15;    ///< [m] points within this of the LiDARs' height make a wall
  int band_min_points = 2;           ///< per cell
  double mismatch_tolerance = 0.2;   ///< [m] a wall this close to the other map's wall agrees
  double mismatch_min_length = 0.5;  ///< [m] shortest mismatch reported
  double coverage_radius = 2.0;      ///< [m] the 3D map speaks only within this of its walls

  // The previous version outside the region the update changed.
  double tile_size = 2.0;       ///< [m]
  int tile_min_cells = 200;     ///< cells both versions know, for a tile to count
  double tile_min_omega = 0.9;  ///< tiles below this agreement become findings
  double change_margin = 1.0;   ///< [m] around the changed regions, not compared

  template <class V>
  void visit(V& v) {
    v.field("occupied_thresh", occupied_thresh, {"", "a cell is occupied at or above", 0.5, 1});
    v.field("free_thresh", free_thresh, {"", "a cell is free at or below", 0, 0.5});
    v.field("speckle_max_cells", speckle_max_cells,
            {"cells", "an isolated occupied component this small is speckle", 1, 100});
    v.field("speckle_cluster_m", speckle_cluster_m, {"m", "speckle closer than this is one finding", 0, 20});
    v.field("hole_min_area", hole_min_area, {"m^2", "smallest unknown hole in free space reported", 0, 1e4});
    v.field("hole_blocking_area", hole_blocking_area,
            {"m^2", "an unknown hole this large blocks the sign-off", 0, 1e6});
    v.field("hole_free_border", hole_free_border, {"", "share of a hole's border that is free", 0, 1});
    v.field("leak_min_area", leak_min_area, {"m^2", "smallest free patch behind a wall reported", 0, 1e4});
    v.field("leak_wall_max", leak_wall_max, {"m", "thickest wall a leak is seen through", 0.01, 5});
    v.field("double_wall_min", double_wall_min, {"m", "narrowest gap between double walls", 0.01, 5});
    v.field("double_wall_max", double_wall_max, {"m", "widest gap between double walls", 0.05, 10});
    v.field("double_wall_length", double_wall_length, {"m", "shortest double wall", 0.1, 100});
    v.field("double_wall_elongation", double_wall_elongation, {"", "a double wall's length over its gap", 1, 100});
    v.field("band_half_height", band_half_height,
            {"m", "3D points this close to the 2D LiDARs' height are walls", 0.01, 2});
    v.field("band_min_points", band_min_points, {"", "3D points per cell for a wall", 1, 1000});
    v.field("mismatch_tolerance", mismatch_tolerance, {"m", "a wall this close to the other map's agrees", 0, 5});
    v.field("mismatch_min_length", mismatch_min_length, {"m", "shortest 2D/3D mismatch reported", 0, 100});
    v.field("coverage_radius", coverage_radius, {"m", "the 3D map is compared within this of its walls", 0, 50});
    v.field("tile_size", tile_size, {"m", "tile of the comparison with the previous version", 0.2, 100});
    v.field("tile_min_cells", tile_min_cells, {"cells", "cells both versions know, for a tile to count", 1, 1000000});
    v.field("tile_min_omega", tile_min_omega, {"", "tiles agreeing less than this become findings", 0, 1});
    v.field("change_margin", change_margin, {"m", "margin around the changed regions, not compared", 0, 50});
  }
};

}  // namespace adit::review
